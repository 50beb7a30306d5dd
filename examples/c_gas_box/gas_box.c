/* A well-mixed gas box as a fluid code for kiln, written against kiln/bridge.h alone: the
 * smallest complete adapter (bridge/README.md, "Building an adapter outside kiln").
 *
 * The box is one cell of air through which a steady stream flows (a continuously stirred tank):
 * the particles' heat and vapour mix into all of it at once. Its energy is the mixture enthalpy
 * h = c_p (T - Tr) + Y L, Tr = 298.15 K, L = 2.4417e6 J/kg (water's latent heat at Tr), as in
 * kiln-fluid (docs/coupling.md): the vapour's enthalpy source carries the latent heat into Y L, not
 * into the temperature. Per window dT, with the box's gas mass M held constant (the outflow
 * carries the evaporated vapour away), backward Euler:
 *   M Y1 = M Y0 + m_in Y_in dT - m_out Y1 dT + s_v V dT,     m_out = m_in + s_v V
 *   M h1 = M h0 + m_in h_in dT - m_out h1 dT + (q + h_v) V dT
 * so the books (kiln_bridge_ledger_append) close to rounding in every window by construction.
 * Properties: dry air, c_p = 1007 J/(kg K), mu = 2.17e-5 Pa s, rho = p M_air / (R T_in).
 *
 * Usage (as the runner starts a fluid code): gas_box SCENE --out DIR [--threads N]
 * The box's size, inlet and state are the constants below (the scene's [fluid] tables are for
 * kiln-fluid; this example reads only what kiln-particles writes to DIR/kiln-bridge.settings). */
#include "gas_box.h"

#include <stdio.h>
#include <string.h>

#include "kiln/bridge.h"

enum { GAS_FIELDS = 7 };
static const char* const gas_fields[GAS_FIELDS] = {"gas_velocity",  "gas_pressure_gradient", "gas_temperature",
                                                   "vapour_mass_fraction", "gas_density", "gas_viscosity",
                                                   "gas_pressure"};

typedef struct box {
  double size[3];    /* m */
  double inlet_velocity, inlet_temperature, inlet_vapour; /* m/s (along x), K, kg/kg */
  double pressure;   /* Pa */
  double T, Y;       /* the box's state */
  double mass, volume, inflow; /* kg, m3, kg/s */
  kiln_bridge_ledger_row books;
} box;

static const double c_p = 1007.0, viscosity = 2.17e-5, t_ref = 298.15, latent_heat = 2.4417e6;

static double enthalpy(double T, double Y) { return c_p * (T - t_ref) + Y * latent_heat; } /* J/kg */

static void box_init(box* b) {
  memset(b, 0, sizeof *b);
  b->size[0] = 0.15, b->size[1] = 0.09, b->size[2] = 0.09;
  b->inlet_velocity = 0.5, b->inlet_temperature = 373.15, b->inlet_vapour = 0.005;
  b->pressure = 101325.0;
  b->T = b->inlet_temperature, b->Y = b->inlet_vapour;
  const double rho = b->pressure * 0.0289647 / (8.314462618 * b->inlet_temperature);
  b->volume = b->size[0] * b->size[1] * b->size[2];
  b->mass = rho * b->volume;
  b->inflow = rho * b->inlet_velocity * b->size[1] * b->size[2];
  b->books.mass.stored = b->books.mass.stored_at_start = b->mass;
  b->books.energy.stored = b->books.energy.stored_at_start = b->mass * enthalpy(b->T, b->Y);
  b->books.vapour.stored = b->books.vapour.stored_at_start = b->mass * b->Y;
}

/* This window's value of one outgoing field (components values). */
static void gas_value(const box* b, const char* name, double out[3]) {
  out[0] = out[1] = out[2] = 0.0;
  if (!strcmp(name, "gas_velocity")) out[0] = b->inlet_velocity;
  else if (!strcmp(name, "gas_temperature")) out[0] = b->T;
  else if (!strcmp(name, "vapour_mass_fraction")) out[0] = b->Y;
  else if (!strcmp(name, "gas_density")) out[0] = b->mass / b->volume;
  else if (!strcmp(name, "gas_viscosity")) out[0] = viscosity;
  else if (!strcmp(name, "gas_pressure")) out[0] = b->pressure;
}

/* A received source's value, 0 when the particles do not send it (their models need no such field). */
static double source(kiln_bridge_t* h, const char* name) {
  const double* v = NULL;
  size_t n = 0;
  if (!kiln_bridge_receives(h, name) || kiln_bridge_get_field(h, name, &v, &n) != KILN_BRIDGE_OK || n < 1) return 0.0;
  return v[0];
}

/* One window of the box (equations at the top). */
static void box_advance(box* b, double q, double h_v, double s_v, double dT) {
  const double outflow = b->inflow + s_v * b->volume;
  const double e0 = b->mass * enthalpy(b->T, b->Y);
  const double e_in = b->inflow * enthalpy(b->inlet_temperature, b->inlet_vapour) * dT;
  const double e_src = (q + h_v) * b->volume * dT;
  const double v_in = b->inflow * b->inlet_vapour * dT, v_src = s_v * b->volume * dT;
  b->Y = (b->mass * b->Y + v_in + v_src) / (b->mass + outflow * dT);
  const double h1 = (e0 + e_in + e_src) / (b->mass + outflow * dT);
  b->T = t_ref + (h1 - b->Y * latent_heat) / c_p;
  kiln_bridge_ledger_row* r = &b->books;
  r->mass.in += b->inflow * dT, r->mass.out += outflow * dT, r->mass.source += v_src;
  r->energy.in += e_in, r->energy.out += outflow * h1 * dT, r->energy.source += e_src;
  r->energy.stored = b->mass * h1;
  r->vapour.in += v_in, r->vapour.out += outflow * b->Y * dT, r->vapour.source += v_src;
  r->vapour.stored = b->mass * b->Y;
  r->heat_received_J += q * b->volume * dT, r->vapour_enthalpy_received_J += h_v * b->volume * dT;
  r->vapour_received_kg += v_src;
}

static int failed(kiln_bridge_t* h, const char* where) {
  const int status = h ? kiln_bridge_exit_status(h) : 1;
  fprintf(stderr, "gas_box: %s: %s\n", where, h ? kiln_bridge_last_error(h) : "out of memory");
  kiln_bridge_destroy(h);
  return status ? status : 1;
}

static int declare(kiln_bridge_t* h, const box* b) {
  for (int i = 0; i < GAS_FIELDS; ++i)
    if (kiln_bridge_catalogue_write(h, gas_fields[i])) return 1;
  const char* sources[] = {"solid_volume_fraction", "heat_source", "vapour_source", "vapour_enthalpy_source"};
  for (int i = 0; i < 4; ++i)
    if (kiln_bridge_catalogue_read(h, sources[i], 0)) return 1;
  const double origin[3] = {0, 0, 0};
  const uint64_t one[3] = {1, 1, 1};
  return kiln_bridge_cells_block(h, origin, b->size, one, NULL);
}

static int send_gas(kiln_bridge_t* h, const box* b) {
  for (int i = 0; i < GAS_FIELDS; ++i) {
    if (!kiln_bridge_sends(h, gas_fields[i])) continue;
    double* values = NULL;
    size_t n = 0;
    if (kiln_bridge_field_buffer(h, gas_fields[i], &values, &n)) return 1;
    double v[3];
    gas_value(b, gas_fields[i], v);
    for (size_t k = 0; k < n; ++k) values[k] = v[k % 3];
  }
  return kiln_bridge_send(h);
}

int kiln_gas_box_run(const char* run_folder) {
  box b;
  box_init(&b);
  kiln_bridge_fluid_settings s;
  kiln_bridge_fluid_settings_init(&s);
  s.run_folder = run_folder;  /* endpoint, scheme and timeouts as the scene's [coupling] says */
  s.code_name = "c-gas-box";
  kiln_bridge_t* h = NULL;
  if (kiln_bridge_fluid_create(&s, &h)) return failed(h, "create");
  if (declare(h, &b)) return failed(h, "fields and cells");
  if (kiln_bridge_connect(h)) return failed(h, "connect");
  kiln_bridge_window w;
  int more = 0;
  for (;;) {
    if (kiln_bridge_next_window(h, &w, &more)) return failed(h, "next window");
    if (!more) break;
    if (send_gas(h, &b)) return failed(h, "send");
    if (kiln_bridge_receive(h)) return failed(h, "receive");
    box_advance(&b, source(h, "heat_source"), source(h, "vapour_enthalpy_source"), source(h, "vapour_source"), w.dT);
    b.books.windows = w.index + 1, b.books.time_s = w.t + w.dT, b.books.window_s = w.dT, b.books.steps = w.index + 1;
    if (kiln_bridge_ledger_append(h, run_folder, &b.books)) return failed(h, "balance.csv");
  }
  kiln_bridge_destroy(h);
  return 0;
}
