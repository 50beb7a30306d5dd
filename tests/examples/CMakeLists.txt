# The example foreign fluid codes in examples/: their own model tests (pure Python, Debian's numpy).
add_test(NAME examples.plug_flow_fluid.model
         COMMAND /usr/bin/python3 -m unittest -v test_plug_flow
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/examples/plug_flow_fluid)
set_tests_properties(examples.plug_flow_fluid.model PROPERTIES LABELS unit)
