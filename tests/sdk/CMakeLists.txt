# Stand-ins for device SDKs that cannot run here, so the bridges compile and run in the tests.
add_subdirectory(arcore)
