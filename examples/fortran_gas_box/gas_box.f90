! The well-mixed gas box of examples/c_gas_box (same equations, documented in gas_box.c) written in
! Fortran 2003 against the kiln_bridge module (bridge/fortran/kiln_bridge.f90).
! Usage (as the runner starts a fluid code): gas_box_f SCENE --out DIR [--threads N]
program gas_box_f
  use, intrinsic :: iso_c_binding
  use kiln_bridge
  implicit none

  character(len=*), parameter :: gas_fields(7) = [character(len=21) :: "gas_velocity", "gas_pressure_gradient", &
      "gas_temperature", "vapour_mass_fraction", "gas_density", "gas_viscosity", "gas_pressure"]
  character(len=*), parameter :: sources(4) = [character(len=22) :: "solid_volume_fraction", "heat_source", &
      "vapour_source", "vapour_enthalpy_source"]
  real(c_double), parameter :: c_p = 1007.0d0, viscosity = 2.17d-5, t_ref = 298.15d0, latent_heat = 2.4417d6
  real(c_double), parameter :: box_size(3) = [0.15d0, 0.09d0, 0.09d0], origin(3) = 0
  real(c_double), parameter :: u_in = 0.5d0, t_in = 373.15d0, y_in = 0.005d0, pressure = 101325.0d0

  type(kiln_bridge_fluid_settings) :: s
  type(kiln_bridge_window) :: w
  type(kiln_bridge_ledger_row) :: books
  type(c_ptr) :: h
  character(kind=c_char, len=:), allocatable, target :: run_folder, code_name
  character(len=4096) :: arg
  real(c_double) :: T, Y, mass, volume, inflow, rho
  integer(c_int) :: more, i
  integer :: k

  interface
    subroutine c_exit(status) bind(c, name="exit")   ! C's exit: the atexit handlers run, the status is ours
      import :: c_int
      integer(c_int), value :: status
    end subroutine
  end interface

  run_folder = ""
  do k = 1, command_argument_count() - 1
    call get_command_argument(k, arg)
    if (trim(arg) == "--out") then
      call get_command_argument(k + 1, arg)
      run_folder = kb_c_string(arg)
    end if
  end do
  if (len(run_folder) == 0) then
    write (0, '(a)') "usage: gas_box_f SCENE --out DIR [--threads N]"
    stop 2
  end if

  volume = product(box_size)
  rho = pressure * 0.0289647d0 / (8.314462618d0 * t_in)
  mass = rho * volume
  inflow = rho * u_in * box_size(2) * box_size(3)
  T = t_in
  Y = y_in
  books%mass%stored = mass;  books%mass%stored_at_start = mass
  books%energy%stored = mass * enthalpy(T, Y);  books%energy%stored_at_start = books%energy%stored
  books%vapour%stored = mass * Y;  books%vapour%stored_at_start = books%vapour%stored

  call kiln_bridge_fluid_settings_init(s)
  code_name = kb_c_string("fortran-gas-box")
  s%code_name = c_loc(code_name)
  s%run_folder = c_loc(run_folder)   ! endpoint, scheme and timeouts as the scene's [coupling] says
  call check(kiln_bridge_fluid_create(s, h), "create")
  do i = 1, size(gas_fields)
    call check(kiln_bridge_catalogue_write(h, kb_c_string(gas_fields(i))), "fields")
  end do
  do i = 1, size(sources)
    call check(kiln_bridge_catalogue_read(h, kb_c_string(sources(i)), 0_c_int), "fields")
  end do
  call check(kiln_bridge_cells_block(h, origin, box_size, [1_c_int64_t, 1_c_int64_t, 1_c_int64_t], c_null_ptr), "cells")
  call check(kiln_bridge_connect(h), "connect")

  do
    call check(kiln_bridge_next_window(h, w, more), "next window")
    if (more == 0) exit
    call send_gas()
    call check(kiln_bridge_receive(h), "receive")
    call advance(source("heat_source"), source("vapour_enthalpy_source"), source("vapour_source"), w%dT)
    books%windows = w%index + 1;  books%time_s = w%t + w%dT;  books%window_s = w%dT;  books%steps = w%index + 1
    call check(kiln_bridge_ledger_append(h, run_folder, books), "balance.csv")
  end do
  call kiln_bridge_destroy(h)

contains

  subroutine check(status, where)
    integer(c_int), intent(in) :: status
    character(len=*), intent(in) :: where
    integer(c_int) :: exit_status
    if (status == KILN_BRIDGE_OK) return
    write (0, '(a)') "gas_box_f: " // where // ": " // kb_last_error(h)
    exit_status = kiln_bridge_exit_status(h)
    call kiln_bridge_destroy(h)
    if (exit_status == 0) exit_status = 1
    call c_exit(exit_status)
  end subroutine

  subroutine send_gas()
    real(c_double) :: v(3)
    integer :: j
    do j = 1, size(gas_fields)
      if (kiln_bridge_sends(h, kb_c_string(gas_fields(j))) == 0) cycle
      v = 0
      select case (trim(gas_fields(j)))
      case ("gas_velocity");          v(1) = u_in
      case ("gas_temperature");       v(1) = T
      case ("vapour_mass_fraction");  v(1) = Y
      case ("gas_density");           v(1) = mass / volume
      case ("gas_viscosity");         v(1) = viscosity
      case ("gas_pressure");          v(1) = pressure
      end select
      if (trim(gas_fields(j)) == "gas_velocity" .or. trim(gas_fields(j)) == "gas_pressure_gradient") then
        call check(kiln_bridge_put_field(h, kb_c_string(gas_fields(j)), v, 3_c_size_t), "send")
      else
        call check(kiln_bridge_put_field(h, kb_c_string(gas_fields(j)), v, 1_c_size_t), "send")
      end if
    end do
    call check(kiln_bridge_send(h), "send")
  end subroutine

  real(c_double) function source(name)
    character(len=*), intent(in) :: name
    real(c_double), pointer :: values(:)
    source = 0
    if (kiln_bridge_receives(h, kb_c_string(name)) == 0) return
    call check(kb_get_field(h, name, values), "receive")
    source = values(1)
  end function

  real(c_double) function enthalpy(temperature, vapour)   ! J/kg: c_p (T - Tr) + Y L, as in gas_box.c
    real(c_double), intent(in) :: temperature, vapour
    enthalpy = c_p * (temperature - t_ref) + vapour * latent_heat
  end function

  subroutine advance(q, h_v, s_v, dT)   ! backward Euler, as in gas_box.c
    real(c_double), intent(in) :: q, h_v, s_v, dT
    real(c_double) :: outflow, e0, e_in, e_src, v_in, v_src, h1
    outflow = inflow + s_v * volume
    e0 = mass * enthalpy(T, Y)
    e_in = inflow * enthalpy(t_in, y_in) * dT
    e_src = (q + h_v) * volume * dT
    v_in = inflow * y_in * dT
    v_src = s_v * volume * dT
    Y = (mass * Y + v_in + v_src) / (mass + outflow * dT)
    h1 = (e0 + e_in + e_src) / (mass + outflow * dT)
    T = t_ref + (h1 - Y * latent_heat) / c_p
    books%mass%in = books%mass%in + inflow * dT
    books%mass%out = books%mass%out + outflow * dT
    books%mass%source = books%mass%source + v_src
    books%energy%in = books%energy%in + e_in
    books%energy%out = books%energy%out + outflow * h1 * dT
    books%energy%source = books%energy%source + e_src
    books%energy%stored = mass * h1
    books%vapour%in = books%vapour%in + v_in
    books%vapour%out = books%vapour%out + outflow * Y * dT
    books%vapour%source = books%vapour%source + v_src
    books%vapour%stored = mass * Y
    books%heat_received_J = books%heat_received_J + q * volume * dT
    books%vapour_enthalpy_received_J = books%vapour_enthalpy_received_J + h_v * volume * dT
    books%vapour_received_kg = books%vapour_received_kg + v_src
  end subroutine

end program gas_box_f
