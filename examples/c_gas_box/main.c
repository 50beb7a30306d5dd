/* gas_box SCENE --out DIR [--threads N]: the arguments the runner gives a fluid code. */
#include <stdio.h>
#include <string.h>

#include "gas_box.h"

int main(int argc, char** argv) {
  const char* out = NULL;
  for (int i = 1; i + 1 < argc; ++i)
    if (!strcmp(argv[i], "--out")) out = argv[i + 1];
  if (!out) {
    fprintf(stderr, "usage: gas_box SCENE --out DIR [--threads N]\n");
    return 2;
  }
  return kiln_gas_box_run(out);
}
