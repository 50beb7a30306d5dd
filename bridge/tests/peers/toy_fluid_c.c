/* toy_fluid_c: the fluid side of the toy exchange (toy_exchange.hpp) written in C against
 * kiln/bridge.h, to prove the C API alone is enough. Usage: toy_fluid_c ENDPOINT RESULT_FILE
 * Exit 0 when every received source matched the closed form; a bridge failure exits with its status. */
#include <stdio.h>
#include <stdlib.h>

#include "kiln/bridge.h"

enum { NX = 16, NY = 12, NZ = 10, CELLS = NX * NY * NZ };

static int fail(kiln_bridge_t* h, const char* where) {
  const int status = kiln_bridge_exit_status(h);
  fprintf(stderr, "toy_fluid_c: %s: %s\n", where, kiln_bridge_last_error(h));
  kiln_bridge_destroy(h);
  return status ? status : 1;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: toy_fluid_c ENDPOINT RESULT_FILE\n");
    return 2;
  }
  kiln_bridge_fluid_settings s;
  kiln_bridge_fluid_settings_init(&s);
  s.endpoint = argv[1];
  s.code_name = "toy-fluid-c";
  s.max_frame_bytes = 4096;
  s.connect_timeout_s = 20;
  kiln_bridge_t* h = NULL;
  if (kiln_bridge_fluid_create(&s, &h) != KILN_BRIDGE_OK) return fail(h, "create");

  const double origin[3] = {0, 0, 0}, spacing[3] = {0.5, 0.25, 0.125};
  const uint64_t counts[3] = {NX, NY, NZ};
  static uint8_t solid[CELLS];
  static double T[CELLS];
  for (int i = 0; i < CELLS; ++i) {
    solid[i] = i % 11 == 0;
    T[i] = 300.0 + i;
  }
  if (kiln_bridge_catalogue_write(h, "gas_temperature") || kiln_bridge_catalogue_write(h, "gas_velocity") ||
      kiln_bridge_catalogue_write(h, "gas_pressure") || kiln_bridge_catalogue_read(h, "heat_source", 1) ||
      kiln_bridge_catalogue_read(h, "solid_volume_fraction", 0) || kiln_bridge_catalogue_read(h, "vapour_source", 0) ||
      kiln_bridge_cells_block(h, origin, spacing, counts, solid))
    return fail(h, "offer");
  if (kiln_bridge_connect(h) != KILN_BRIDGE_OK) return fail(h, "connect");
  const int lag = kiln_bridge_scheme(h) == 2 ? 1 : 0;

  kiln_bridge_window w;
  int more = 0;
  for (;;) {
    if (kiln_bridge_next_window(h, &w, &more) != KILN_BRIDGE_OK) return fail(h, "next_window");
    if (!more) break;
    double* u = NULL;
    double* p = NULL;
    size_t nu = 0, np = 0;
    if (kiln_bridge_put_field(h, "gas_temperature", T, CELLS) || kiln_bridge_field_buffer(h, "gas_velocity", &u, &nu) ||
        nu != 3 * CELLS)
      return fail(h, "outgoing fields");
    for (int i = 0; i < CELLS; ++i) {
      u[3 * i] = i;
      u[3 * i + 1] = -0.5 * i;
      u[3 * i + 2] = (double)w.index;
    }
    /* gas_pressure is offered but nobody reads it, so it is not exchanged. */
    if (kiln_bridge_sends(h, "gas_pressure")) {
      if (kiln_bridge_field_buffer(h, "gas_pressure", &p, &np)) return fail(h, "gas_pressure");
      for (size_t i = 0; i < np; ++i) p[i] = 101325.0;
    }
    if (kiln_bridge_send(h) || kiln_bridge_receive(h)) return fail(h, "exchange");
    const double* q = NULL;
    const double* phi = NULL;
    size_t nq = 0, nphi = 0;
    if (kiln_bridge_get_field(h, "heat_source", &q, &nq) || kiln_bridge_get_field(h, "solid_volume_fraction", &phi, &nphi))
      return fail(h, "incoming fields");
    for (int i = 0; i < CELLS; ++i) {
      const double expect = 2.0 * (i % 5) + ((double)w.index - lag);
      if (q[i] != expect || phi[i] != (i % 8) / 8.0) {
        fprintf(stderr, "toy_fluid_c: window %llu cell %d: q = %.17g, expected %.17g\n", (unsigned long long)w.index, i,
                q[i], expect);
        kiln_bridge_abort(h, "toy_fluid_c: received sources differ from the closed form");
        kiln_bridge_destroy(h);
        return 1;
      }
      T[i] += 0.5 * q[i];
    }
  }
  FILE* f = fopen(argv[2], "wb");
  if (!f || fwrite(T, sizeof T[0], CELLS, f) != CELLS) return fail(h, "write result");
  fclose(f);
  kiln_bridge_destroy(h);
  printf("toy_fluid_c: finished, all sources exact\n");
  return 0;
}
