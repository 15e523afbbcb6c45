# io/vtk: VTK XML unstructured-grid export, written by our own code (no VTK library).
strata_add_layer(io_vtk SOURCES VtuWriter.cpp PUBLIC_DEPS strata::core)
