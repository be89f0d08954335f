# Google Benchmark programs, one per module that has speed targets; not run by CTest.
foreach(module IN LISTS PDAMP_MODULES)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
        add_subdirectory(${module})
    endif()
endforeach()
