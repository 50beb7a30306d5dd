# ode sources
