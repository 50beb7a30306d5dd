/* kiln bridge C API: the fluid role for C and Fortran codes (PROTOCOL.md is the contract).
 *
 * Every call takes the opaque handle, returns a status (KILN_BRIDGE_OK = 0) and never aborts the
 * process; kiln_bridge_last_error(h) explains the last failure. There is no global state: several
 * handles may live in one process. A handle is used by one thread at a time.
 *
 *   kiln_bridge_fluid_settings s;  kiln_bridge_fluid_settings_init(&s);
 *   s.endpoint = "ipc:///run/dir/kiln-bridge.sock";  s.code_name = "my-cfd";
 *   kiln_bridge_t* h;  if (kiln_bridge_fluid_create(&s, &h)) { puts(kiln_bridge_last_error(h)); ... }
 *   kiln_bridge_catalogue_write(h, "gas_temperature");  kiln_bridge_catalogue_read(h, "heat_source", 1);
 *   kiln_bridge_cells_block(h, origin, spacing, counts, NULL);
 *   kiln_bridge_connect(h);
 *   kiln_bridge_window w;  int more;
 *   while (kiln_bridge_next_window(h, &w, &more) == KILN_BRIDGE_OK && more) {
 *     kiln_bridge_put_field(h, "gas_temperature", T, n);  kiln_bridge_send(h);
 *     kiln_bridge_receive(h);  kiln_bridge_get_field(h, "heat_source", &q, &n);  ... advance ...
 *   }
 *   kiln_bridge_destroy(h);
 */
#ifndef KILN_BRIDGE_H
#define KILN_BRIDGE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct kiln_bridge kiln_bridge_t;

/* 1..20 are the protocol's error codes (PROTOCOL.md section 8); 100.. are API misuse. */
typedef enum kiln_bridge_status {
  KILN_BRIDGE_OK = 0,
  KILN_BRIDGE_VERSION_MISMATCH = 1,
  KILN_BRIDGE_MISSING_FIELD = 2,
  KILN_BRIDGE_DUPLICATE_ROLE = 3,
  KILN_BRIDGE_SCHEMA_MISMATCH = 4,
  KILN_BRIDGE_MALFORMED_MESSAGE = 5,
  KILN_BRIDGE_BAD_ARRAY = 6,
  KILN_BRIDGE_FRAME_TOO_LARGE = 7,
  KILN_BRIDGE_UNEXPECTED_MESSAGE = 8,
  KILN_BRIDGE_PEER_LOST = 9,
  KILN_BRIDGE_STALL_TIMEOUT = 10,
  KILN_BRIDGE_CONNECT_TIMEOUT = 11,
  KILN_BRIDGE_PEER_ABORTED = 12,
  KILN_BRIDGE_LOCAL_FAILURE = 13,
  KILN_BRIDGE_BAD_CELLS = 14,
  KILN_BRIDGE_UNSUPPORTED = 15,
  KILN_BRIDGE_BAD_SETTINGS = 16,
  KILN_BRIDGE_TRACE_MISMATCH = 17,
  KILN_BRIDGE_INTERNAL = 18,
  KILN_BRIDGE_AUTH_FAILED = 19,
  KILN_BRIDGE_BAD_VALUE = 20,
  KILN_BRIDGE_INVALID_ARGUMENT = 100, /* NULL pointer, unknown field, wrong length */
  KILN_BRIDGE_INVALID_STATE = 101,    /* call out of order */
  KILN_BRIDGE_OUT_OF_MEMORY = 102
} kiln_bridge_status;

typedef struct kiln_bridge_fluid_settings {
  const char* endpoint;         /* the controller's endpoint (required) */
  const char* code_name;        /* shown to the controller, default "c-fluid" */
  const char* code_version;     /* may be NULL */
  double connect_timeout_s;     /* wait for WELCOME, default 60 */
  double exit_grace_s;          /* see FluidSettings::exit_grace_s; default 5, < 0: never */
  size_t max_frame_bytes;       /* default 4 MiB */
  int offer_serial;             /* schemes this code can run (non-zero: yes), default both */
  int offer_parallel;
  const char* trace_path;       /* record the session to this HDF5 file; NULL: no */
  const char* curve_server_key; /* CURVE (tcp): the controller's public key, Z85; NULL: no CURVE */
  const char* curve_public_key; /* own keys, Z85; NULL: a fresh pair */
  const char* curve_secret_key;
  double progress_timeout_s;    /* the controller's STATUS progress standing still this long: stall; default 120 */
} kiln_bridge_fluid_settings;

typedef struct kiln_bridge_window {
  uint64_t index;
  double t;  /* s */
  double dT; /* s */
  uint32_t iteration;
} kiln_bridge_window;

void kiln_bridge_fluid_settings_init(kiln_bridge_fluid_settings* settings);

/* Creates a fluid handle. *out is set even when the call fails (except out of memory, then NULL)
 * so that kiln_bridge_last_error can explain; destroy it in any case. */
kiln_bridge_status kiln_bridge_fluid_create(const kiln_bridge_fluid_settings* settings, kiln_bridge_t** out);
/* Ends the handle; an unfinished session sends ABORT so the controller stops at once. NULL is fine. */
void kiln_bridge_destroy(kiln_bridge_t* h);
/* The text of the last failure ("" when none); valid until the next call on h. */
const char* kiln_bridge_last_error(const kiln_bridge_t* h);
/* The process exit status a program should use for the last failure (64 + code), 0 when none. */
int kiln_bridge_exit_status(const kiln_bridge_t* h);

/* Before connect: fields this code writes and reads (location: cells), and its cells. */
kiln_bridge_status kiln_bridge_write_field(kiln_bridge_t* h, const char* name, int components, const char* unit);
kiln_bridge_status kiln_bridge_read_field(kiln_bridge_t* h, const char* name, int components, const char* unit,
                                          int required);
kiln_bridge_status kiln_bridge_catalogue_write(kiln_bridge_t* h, const char* name);
kiln_bridge_status kiln_bridge_catalogue_read(kiln_bridge_t* h, const char* name, int required);
/* A block of counts[0] x counts[1] x counts[2] cells, x fastest; solid: one byte a cell (1 = solid), or NULL. */
kiln_bridge_status kiln_bridge_cells_block(kiln_bridge_t* h, const double origin[3], const double spacing[3],
                                           const uint64_t counts[3], const uint8_t* solid);
/* n cells: centroids x,y,z interleaved (3 n values, m) and volumes (n values, m3). */
kiln_bridge_status kiln_bridge_cells_cloud(kiln_bridge_t* h, uint64_t n, const double* centroids, const double* volumes);
/* HELLO, WELCOME (or REJECT), cells. */
kiln_bridge_status kiln_bridge_connect(kiln_bridge_t* h);
/* After connect: 1 = serial, 2 = parallel (0 before). */
int kiln_bridge_scheme(const kiln_bridge_t* h);

/* After connect: 1 when the field is exchanged towards the controller (negotiated), else 0. */
int kiln_bridge_sends(const kiln_bridge_t* h, const char* name);
/* After connect: 1 when the controller sends this field, else 0. */
int kiln_bridge_receives(const kiln_bridge_t* h, const char* name);

/* The next window; *more = 0 when the controller ended the run (GOODBYE is answered). */
kiln_bridge_status kiln_bridge_next_window(kiln_bridge_t* h, kiln_bridge_window* window, int* more);
/* This window's outgoing array of a field, to fill in place (zero-copy); *n values. */
kiln_bridge_status kiln_bridge_field_buffer(kiln_bridge_t* h, const char* name, double** values, size_t* n);
/* Copies n values into this window's outgoing field. */
kiln_bridge_status kiln_bridge_put_field(kiln_bridge_t* h, const char* name, const double* values, size_t n);
/* Sends every outgoing field of this window. */
kiln_bridge_status kiln_bridge_send(kiln_bridge_t* h);
/* Waits for the controller's fields of this window. */
kiln_bridge_status kiln_bridge_receive(kiln_bridge_t* h);
/* A received field: *values stays valid until the next kiln_bridge_receive or destroy. */
kiln_bridge_status kiln_bridge_get_field(kiln_bridge_t* h, const char* name, const double** values, size_t* n);

/* This window's fraction done (simulated time), in [0, 1]; a negative value: not measured. Once a code
 * reports progress it must keep it moving (or report -1) while it computes (PROTOCOL.md section 9). */
kiln_bridge_status kiln_bridge_progress(kiln_bridge_t* h, double fraction);
/* KILN_BRIDGE_OK, or the failure that happened since the last call (peer lost, ABORT, ...). */
kiln_bridge_status kiln_bridge_check(kiln_bridge_t* h);
/* Tells the controller this code gives up; the handle is unusable afterwards. */
kiln_bridge_status kiln_bridge_abort(kiln_bridge_t* h, const char* reason);

#ifdef __cplusplus
}
#endif

#endif /* KILN_BRIDGE_H */
