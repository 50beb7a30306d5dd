# kiln-bench-bridge: field exchange throughput and small-message round trip of the bridge against
# raw zero-copy libzmq, measured in the same run (prints a table; not a test).
add_executable(kiln-bench-bridge field_exchange.cpp)
target_link_libraries(kiln-bench-bridge PRIVATE kiln::bridge fmt::fmt cppzmq CLI11::CLI11 Threads::Threads kiln_warnings)
