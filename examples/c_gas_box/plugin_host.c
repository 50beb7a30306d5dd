/* A host program that loads the gas box as a plug-in, the way a CFD code loads a UDF or a function
 * object: dlopen(libgas_box_plugin.so), then calls its entry point. It checks that the bridge is a
 * polite guest: the host's own atexit handler runs and the host decides its exit status, whatever
 * happened to the coupling peer.
 * Usage: gas_box_host PLUGIN.so SCENE --out DIR [--threads N] */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void host_exit_handler(void) { fprintf(stderr, "gas_box_host: atexit handler ran\n"); }

int main(int argc, char** argv) {
  const char* out = NULL;
  for (int i = 2; i + 1 < argc; ++i)
    if (!strcmp(argv[i], "--out")) out = argv[i + 1];
  if (argc < 3 || !out) {
    fprintf(stderr, "usage: gas_box_host PLUGIN.so SCENE --out DIR [--threads N]\n");
    return 2;
  }
  atexit(host_exit_handler);
  void* plugin = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!plugin) {
    fprintf(stderr, "gas_box_host: %s\n", dlerror());
    return 1;
  }
  int (*run)(const char*) = NULL;
  *(void**)(&run) = dlsym(plugin, "kiln_gas_box_run");
  if (!run) {
    fprintf(stderr, "gas_box_host: %s\n", dlerror());
    return 1;
  }
  const int status = run(out);
  fprintf(stderr, "gas_box_host: the plug-in returned %d; the host carries on\n", status);
  dlclose(plugin);
  return status;
}
