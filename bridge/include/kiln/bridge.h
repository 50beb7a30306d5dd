/* kiln bridge C API: the fluid role for C and Fortran codes (PROTOCOL.md is the contract).
 * Link: `pkg-config --cflags --libs kiln_bridge` (libkiln_bridge.so needs only libzmq and the C++
 * runtime); bridge/README.md, "Building an adapter outside kiln".
 *
 * Embedded by design, so that it can live in a plug-in inside another program's process:
 *  - it never ends the process: a failure is returned by the next call (exit_grace_s defaults to
 *    -1 here; set it >= 0 only in a program of your own that wants the bridge to end it);
 *  - it leaves the host's malloc alone unless tune_malloc is set;
 *  - it writes messages only through the log callback (default: stderr) at log_level and above;
 *  - its threads (one I/O thread and libzmq's two per handle) block every signal, so the host's
 *    signal handlers run on the host's threads;
 *  - no global state: several handles may live in one process. A handle is used by one thread at
 *    a time (any one; the log callback is called on that thread or on the handle's I/O thread).
 *
 * Every call returns a status (KILN_BRIDGE_OK = 0). kiln_bridge_last_error(h) explains the last
 * failure; the text stays valid until kiln_bridge_destroy(h), and kiln_bridge_error_text copies it.
 * After a protocol failure (codes 1..20: the peer was lost, aborted, ...) the session is over and
 * every later call returns KILN_BRIDGE_SESSION_ENDED naming that failure.
 *
 *   kiln_bridge_fluid_settings s;  kiln_bridge_fluid_settings_init(&s);
 *   s.run_folder = argv[3];  s.code_name = "my-cfd";  // endpoint, scheme, timeouts as the scene says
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

/* 1..20 are the protocol's error codes (PROTOCOL.md section 8); 100.. are this API's own. */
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
  KILN_BRIDGE_INVALID_ARGUMENT = 100, /* NULL pointer, unknown or duplicate field, wrong length */
  KILN_BRIDGE_INVALID_STATE = 101,    /* call out of order (e.g. get_field before this window's receive) */
  KILN_BRIDGE_OUT_OF_MEMORY = 102,
  KILN_BRIDGE_UNFILLED_FIELD = 103,   /* send with an outgoing field neither put nor filled this window */
  KILN_BRIDGE_SESSION_ENDED = 104,    /* the session failed earlier (last_error names why): destroy h */
  KILN_BRIDGE_TIMEOUT = 105           /* kiln_bridge_wait: nothing yet; the handle stays usable */
} kiln_bridge_status;

typedef enum kiln_bridge_log_level {
  KILN_BRIDGE_LOG_DEBUG = 0,
  KILN_BRIDGE_LOG_INFO = 1,
  KILN_BRIDGE_LOG_WARN = 2,
  KILN_BRIDGE_LOG_ERROR = 3,
  KILN_BRIDGE_LOG_OFF = 4
} kiln_bridge_log_level;

/* Receives one message (no trailing newline; valid during the call only). */
typedef void (*kiln_bridge_log_fn)(int level, const char* message, void* user);

typedef struct kiln_bridge_fluid_settings {
  const char* endpoint;         /* the controller's endpoint (required unless run_folder is given) */
  const char* code_name;        /* shown to the controller, default "c-fluid" */
  const char* code_version;     /* may be NULL */
  double connect_timeout_s;     /* wait for WELCOME, default 60 */
  double exit_grace_s;          /* >= 0: end the process this long after an unhandled failure; default -1: never */
  size_t max_frame_bytes;       /* default 4 MiB */
  int offer_serial;             /* schemes this code can run (non-zero: yes), default both */
  int offer_parallel;
  const char* trace_path;       /* must be NULL: recording is in kiln's trace library, not here (record on the
                                   controller side: [coupling] record_trace = true) */
  const char* curve_server_key; /* CURVE (tcp): the controller's public key, Z85; NULL: no CURVE */
  const char* curve_public_key; /* own keys, Z85; NULL: a fresh pair */
  const char* curve_secret_key;
  double progress_timeout_s;    /* the controller's STATUS progress standing still this long: stall; default 120 */
  /* The --out folder the runner gives a fluid code: endpoint, scheme, timeouts and CURVE keys are then read
   * from RUN_FOLDER/kiln-bridge.settings, which kiln-particles writes from the scene's [coupling] table
   * (bridge/README.md); they replace the values above. NULL: use the values above. */
  const char* run_folder;
  int tune_malloc;              /* non-zero: raise glibc's mmap/trim thresholds (faster large windows); default 0 */
  kiln_bridge_log_fn log;       /* NULL: "kiln-bridge: <level>: <text>" lines on stderr */
  void* log_user;               /* passed to log */
  int log_level;                /* kiln_bridge_log_level; default KILN_BRIDGE_LOG_INFO */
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
/* The text of the last failure ("" when none). Successful calls leave it; the pointer stays valid until
 * kiln_bridge_destroy(h) even after later failures. */
const char* kiln_bridge_last_error(const kiln_bridge_t* h);
/* Copies the last failure's text into buf (always NUL-terminated when size > 0); returns its full length. */
size_t kiln_bridge_error_text(const kiln_bridge_t* h, char* buf, size_t size);
/* The process exit status a program should use for the last failure: 64 + code for the protocol's codes
 * 1..20 (and for KILN_BRIDGE_SESSION_ENDED, those of the failure that ended it), 1 for codes 100..105
 * (misuse, out of memory, timeout), 0 when the last call succeeded. */
int kiln_bridge_exit_status(const kiln_bridge_t* h);

/* Before connect: fields this code writes and reads (location: cells), and its cells. */
kiln_bridge_status kiln_bridge_write_field(kiln_bridge_t* h, const char* name, int components, const char* unit);
kiln_bridge_status kiln_bridge_read_field(kiln_bridge_t* h, const char* name, int components, const char* unit,
                                          int required);
/* A field by its catalogue name (PROTOCOL.md section 5); a name declared twice is refused at this call. */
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

/* Waits up to timeout_s (0: just look) for the controller's next message; *ready = 1 when the next
 * kiln_bridge_next_window or kiln_bridge_receive will not block. KILN_BRIDGE_OK with *ready = 0 when
 * nothing came in time. The session's stall_timeout_s still counts across repeated waits. */
kiln_bridge_status kiln_bridge_wait(kiln_bridge_t* h, double timeout_s, int* ready);
/* The next window; *more = 0 when the controller ended the run (GOODBYE is answered). */
kiln_bridge_status kiln_bridge_next_window(kiln_bridge_t* h, kiln_bridge_window* window, int* more);
/* This window's outgoing array of a field, to fill in place (zero-copy); *n values. Taking the buffer
 * counts as filling the field. Every negotiated outgoing field must be put or taken before send. */
kiln_bridge_status kiln_bridge_field_buffer(kiln_bridge_t* h, const char* name, double** values, size_t* n);
/* Copies n values into this window's outgoing field. */
kiln_bridge_status kiln_bridge_put_field(kiln_bridge_t* h, const char* name, const double* values, size_t n);
/* Sends every outgoing field of this window; KILN_BRIDGE_UNFILLED_FIELD (naming them) when one was neither
 * put nor taken: nothing is sent then, fill it and call again. */
kiln_bridge_status kiln_bridge_send(kiln_bridge_t* h);
/* Waits for the controller's fields of this window. */
kiln_bridge_status kiln_bridge_receive(kiln_bridge_t* h);
/* A field received in this window: *values stays valid until the next kiln_bridge_next_window, receive or
 * destroy. Before this window's kiln_bridge_receive: KILN_BRIDGE_INVALID_STATE. */
kiln_bridge_status kiln_bridge_get_field(kiln_bridge_t* h, const char* name, const double** values, size_t* n);

/* This window's fraction done (simulated time), in [0, 1]; a negative value: not measured. Once a code
 * reports progress it must keep it moving (or report -1) while it computes (PROTOCOL.md section 9). */
kiln_bridge_status kiln_bridge_progress(kiln_bridge_t* h, double fraction);
/* KILN_BRIDGE_OK, or the failure that happened since the last call (peer lost, ABORT, ...). */
kiln_bridge_status kiln_bridge_check(kiln_bridge_t* h);
/* Tells the controller this code gives up; the handle is unusable afterwards. */
kiln_bridge_status kiln_bridge_abort(kiln_bridge_t* h, const char* reason);

/* The fluid's columns of the cross-process ledger that `./kiln run` checks after a coupled run
 * (docs/coupling.md, "The cross-process ledger"; the same columns as kiln-fluid's balance.csv).
 * kiln_bridge_ledger_append writes one row per window to RUN_FOLDER/balance.csv; the first call also
 * writes the header and the row of the start (time_s - window_s, the stored_at_start values, nothing
 * through yet). The imbalance columns are computed here. Books are cumulative since the start. */
typedef struct kiln_bridge_books {
  double in, out;         /* through inlets and outlets */
  double wall;            /* through walls (energy only; 0 for mass and vapour) */
  double source;          /* from the particles, as this code applied it */
  double stored;          /* held in the gas now */
  double stored_at_start; /* held in the gas at t = 0 */
} kiln_bridge_books;
typedef struct kiln_bridge_ledger_row {
  uint64_t windows;   /* windows done */
  double time_s;      /* simulated time at the end of the window */
  double window_s;    /* the window's length */
  uint64_t steps;     /* this code's time steps so far */
  kiln_bridge_books mass, energy, vapour; /* kg, J, kg */
  /* What arrived from the particles (sum over windows and cells of field x cell volume x window length),
   * and the part of it that fell into solid cells (so not applied). */
  double solid_volume_time_received_m3s, heat_received_J, vapour_received_kg, vapour_enthalpy_received_J;
  double heat_in_solid_cells_J, vapour_in_solid_cells_kg;
} kiln_bridge_ledger_row;
kiln_bridge_status kiln_bridge_ledger_append(kiln_bridge_t* h, const char* run_folder, const kiln_bridge_ledger_row* row);

#ifdef __cplusplus
}
#endif

#endif /* KILN_BRIDGE_H */
