pdamp_add_module(core
    SOURCES atomic_file.cpp error.cpp file_lock.cpp hash.cpp input_file.cpp process.cpp
            staged_folder.cpp units.cpp version.cpp ${CMAKE_CURRENT_BINARY_DIR}/version_string.cpp
    PUBLIC_DEPS Eigen3::Eigen)

# pdamp_version(): written at every build from `git describe` (cmake/WriteVersion.cmake).
add_custom_target(pdamp_version_string
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/version_string.cpp
            -DFALLBACK=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake
    BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version_string.cpp
    VERBATIM)
add_dependencies(pdamp_core pdamp_version_string)
