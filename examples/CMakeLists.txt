# Example programs that use odeval as a library, the way a user's project would.
add_subdirectory(own_integrator)
add_subdirectory(plugins)
