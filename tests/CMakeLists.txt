include(GoogleTest)

# One test executable per module (tests/unit/<module>/), added as the module appears.
foreach(module IN LISTS PDAMP_MODULES)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/CMakeLists.txt)
        add_subdirectory(unit/${module})
    endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
    add_subdirectory(integration)
endif()
add_subdirectory(golden)
add_subdirectory(fuzz)
