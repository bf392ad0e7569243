# The Python module (`import granudamp`): pybind11 over the application services, built when
# Debian's pybind11-dev and python3-dev are there (GRANUDAMP_PYTHON=AUTO) and installed by
# `cmake --install` into the interpreter's dist-packages.
# NO_EXTRAS: no link-time optimization (its link runs serially; the engine the module calls is
# not LTO-compiled, so it gains nothing) and no stripping.
pybind11_add_module(_core MODULE NO_EXTRAS core.cpp)
target_link_libraries(_core PRIVATE granudamp_service)
target_compile_definitions(_core PRIVATE GRANUDAMP_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
target_compile_options(_core PRIVATE ${GRANUDAMP_WARNINGS})
# build/python/granudamp is the package, usable with PYTHONPATH=build/python.
set(package_dir ${CMAKE_BINARY_DIR}/python/granudamp)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
configure_file(granudamp/__init__.py ${package_dir}/__init__.py COPYONLY)

# Under the default prefix, /usr/local/lib/python3.N/dist-packages: on Debian's sys.path.
set(site_packages lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
install(TARGETS _core LIBRARY DESTINATION ${site_packages}/granudamp)
install(FILES granudamp/__init__.py DESTINATION ${site_packages}/granudamp)
