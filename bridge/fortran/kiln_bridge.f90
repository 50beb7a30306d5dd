! Fortran 2003 interface to the kiln bridge's C API (kiln/bridge.h): the same calls, statuses and
! structs through iso_c_binding. Compile this file with your code and link libkiln_bridge:
!   gfortran -c $(pkg-config --variable=includedir kiln_bridge)/kiln/kiln_bridge.f90
!   gfortran my_fluid.f90 kiln_bridge.o $(pkg-config --libs kiln_bridge)
! Strings passed in must end with c_null_char (kb_c_string does it); kb_last_error returns the text.
module kiln_bridge
  use, intrinsic :: iso_c_binding
  implicit none

  integer(c_int), parameter :: KILN_BRIDGE_OK = 0, KILN_BRIDGE_PEER_LOST = 9, KILN_BRIDGE_PEER_ABORTED = 12, &
                               KILN_BRIDGE_INVALID_ARGUMENT = 100, KILN_BRIDGE_INVALID_STATE = 101, &
                               KILN_BRIDGE_UNFILLED_FIELD = 103, KILN_BRIDGE_SESSION_ENDED = 104, &
                               KILN_BRIDGE_TIMEOUT = 105
  integer(c_int), parameter :: KILN_BRIDGE_LOG_DEBUG = 0, KILN_BRIDGE_LOG_INFO = 1, KILN_BRIDGE_LOG_WARN = 2, &
                               KILN_BRIDGE_LOG_ERROR = 3, KILN_BRIDGE_LOG_OFF = 4

  ! Field for field as struct kiln_bridge_fluid_settings (fill it with kiln_bridge_fluid_settings_init).
  type, bind(c) :: kiln_bridge_fluid_settings
    type(c_ptr) :: endpoint = c_null_ptr, code_name = c_null_ptr, code_version = c_null_ptr
    real(c_double) :: connect_timeout_s = 0, exit_grace_s = 0
    integer(c_size_t) :: max_frame_bytes = 0
    integer(c_int) :: offer_serial = 0, offer_parallel = 0
    type(c_ptr) :: trace_path = c_null_ptr, curve_server_key = c_null_ptr, curve_public_key = c_null_ptr, &
                   curve_secret_key = c_null_ptr
    real(c_double) :: progress_timeout_s = 0
    type(c_ptr) :: run_folder = c_null_ptr
    integer(c_int) :: tune_malloc = 0
    type(c_funptr) :: log = c_null_funptr
    type(c_ptr) :: log_user = c_null_ptr
    integer(c_int) :: log_level = 0
  end type

  type, bind(c) :: kiln_bridge_window
    integer(c_int64_t) :: index = 0   ! uint64_t in C
    real(c_double) :: t = 0, dT = 0   ! s
    integer(c_int32_t) :: iteration = 0
  end type

  type, bind(c) :: kiln_bridge_books
    real(c_double) :: in = 0, out = 0, wall = 0, source = 0, stored = 0, stored_at_start = 0
  end type

  type, bind(c) :: kiln_bridge_ledger_row
    integer(c_int64_t) :: windows = 0
    real(c_double) :: time_s = 0, window_s = 0
    integer(c_int64_t) :: steps = 0
    type(kiln_bridge_books) :: mass, energy, vapour
    real(c_double) :: solid_volume_time_received_m3s = 0, heat_received_J = 0, vapour_received_kg = 0, &
                      vapour_enthalpy_received_J = 0, heat_in_solid_cells_J = 0, vapour_in_solid_cells_kg = 0
  end type

  interface
    subroutine kiln_bridge_fluid_settings_init(s) bind(c)
      import :: kiln_bridge_fluid_settings
      type(kiln_bridge_fluid_settings), intent(out) :: s
    end subroutine
    integer(c_int) function kiln_bridge_fluid_create(s, h) bind(c)
      import :: c_int, c_ptr, kiln_bridge_fluid_settings
      type(kiln_bridge_fluid_settings), intent(in) :: s
      type(c_ptr), intent(out) :: h
    end function
    subroutine kiln_bridge_destroy(h) bind(c)
      import :: c_ptr
      type(c_ptr), value :: h
    end subroutine
    type(c_ptr) function kiln_bridge_last_error_c(h) bind(c, name="kiln_bridge_last_error")
      import :: c_ptr
      type(c_ptr), value :: h
    end function
    integer(c_int) function kiln_bridge_exit_status(h) bind(c)
      import :: c_int, c_ptr
      type(c_ptr), value :: h
    end function
    integer(c_int) function kiln_bridge_catalogue_write(h, name) bind(c)
      import :: c_int, c_ptr, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
    end function
    integer(c_int) function kiln_bridge_catalogue_read(h, name, required) bind(c)
      import :: c_int, c_ptr, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int), value :: required
    end function
    integer(c_int) function kiln_bridge_cells_block(h, origin, spacing, counts, solid) bind(c)
      import :: c_int, c_ptr, c_double, c_int64_t
      type(c_ptr), value :: h
      real(c_double), intent(in) :: origin(3), spacing(3)
      integer(c_int64_t), intent(in) :: counts(3)
      type(c_ptr), value :: solid   ! c_null_ptr: no solid cells
    end function
    integer(c_int) function kiln_bridge_connect(h) bind(c)
      import :: c_int, c_ptr
      type(c_ptr), value :: h
    end function
    integer(c_int) function kiln_bridge_scheme(h) bind(c)
      import :: c_int, c_ptr
      type(c_ptr), value :: h
    end function
    integer(c_int) function kiln_bridge_sends(h, name) bind(c)
      import :: c_int, c_ptr, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
    end function
    integer(c_int) function kiln_bridge_receives(h, name) bind(c)
      import :: c_int, c_ptr, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
    end function
    integer(c_int) function kiln_bridge_wait(h, timeout_s, ready) bind(c)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: h
      real(c_double), value :: timeout_s
      integer(c_int), intent(out) :: ready
    end function
    integer(c_int) function kiln_bridge_next_window(h, w, more) bind(c)
      import :: c_int, c_ptr, kiln_bridge_window
      type(c_ptr), value :: h
      type(kiln_bridge_window), intent(out) :: w
      integer(c_int), intent(out) :: more
    end function
    integer(c_int) function kiln_bridge_put_field(h, name, values, n) bind(c)
      import :: c_int, c_ptr, c_char, c_double, c_size_t
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), intent(in) :: values(*)
      integer(c_size_t), value :: n
    end function
    integer(c_int) function kiln_bridge_send(h) bind(c)
      import :: c_int, c_ptr
      type(c_ptr), value :: h
    end function
    integer(c_int) function kiln_bridge_receive(h) bind(c)
      import :: c_int, c_ptr
      type(c_ptr), value :: h
    end function
    integer(c_int) function kiln_bridge_get_field_c(h, name, values, n) bind(c, name="kiln_bridge_get_field")
      import :: c_int, c_ptr, c_char, c_size_t
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      type(c_ptr), intent(out) :: values
      integer(c_size_t), intent(out) :: n
    end function
    integer(c_int) function kiln_bridge_check(h) bind(c)
      import :: c_int, c_ptr
      type(c_ptr), value :: h
    end function
    integer(c_int) function kiln_bridge_abort(h, reason) bind(c)
      import :: c_int, c_ptr, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: reason(*)
    end function
    integer(c_int) function kiln_bridge_ledger_append(h, run_folder, row) bind(c)
      import :: c_int, c_ptr, c_char, kiln_bridge_ledger_row
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: run_folder(*)
      type(kiln_bridge_ledger_row), intent(in) :: row
    end function
    integer(c_size_t) function c_strlen(s) bind(c, name="strlen")
      import :: c_size_t, c_ptr
      type(c_ptr), value :: s
    end function
  end interface

contains

  !> A Fortran string as a NUL-terminated C string (trailing blanks dropped).
  function kb_c_string(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=:), allocatable :: c
    c = trim(s) // c_null_char
  end function

  !> The text of the handle's last failure.
  function kb_last_error(h) result(text)
    type(c_ptr), intent(in) :: h
    character(len=:), allocatable :: text
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    type(c_ptr) :: p
    p = kiln_bridge_last_error_c(h)
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: text)
    do i = 1, n
      text(i:i) = chars(i)
    end do
  end function

  !> A received field as a Fortran pointer (valid until the next next_window, receive or destroy).
  integer(c_int) function kb_get_field(h, name, values) result(status)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    real(c_double), pointer, intent(out) :: values(:)
    type(c_ptr) :: p
    integer(c_size_t) :: n
    nullify(values)
    status = kiln_bridge_get_field_c(h, kb_c_string(name), p, n)
    if (status == KILN_BRIDGE_OK) call c_f_pointer(p, values, [n])
  end function

end module kiln_bridge
