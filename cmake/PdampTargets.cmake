# Helpers that give every pdamp target the same warnings, sanitizers and layout.

function(pdamp_target_options target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                             -Wold-style-cast -Wcast-align -Wconversion-null)
    # GCC 12 reports -Wrestrict falsely on std::string concatenation at -O2/-O3 (GCC bug 105329).
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
        target_compile_options(${target} PRIVATE -Wno-restrict)
    endif()
    if(PDAMP_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(PDAMP_SANITIZE)
        target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
        target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    endif()
endfunction()

# pdamp_add_module(NAME SOURCES a.cpp ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Creates the static library pdamp_<NAME> with the alias pdamp::<NAME>.
function(pdamp_add_module name)
    cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
    add_library(pdamp_${name} STATIC ${ARG_SOURCES})
    add_library(pdamp::${name} ALIAS pdamp_${name})
    target_include_directories(pdamp_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(pdamp_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    pdamp_target_options(pdamp_${name})
endfunction()

# pdamp_add_test(NAME SOURCES a.cpp ... DEPS ... [LABELS slow])
# A GoogleTest executable whose tests CTest discovers one by one.
function(pdamp_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    pdamp_target_options(${name})
    if(NOT ARG_LABELS)
        set(ARG_LABELS fast)
    endif()
    # The tests' scratch folders and caches live under the build tree: two checkouts' test
    # runs at once must not read each other's caches, written by other code.
    set(scratch ${CMAKE_BINARY_DIR}/test-tmp)
    file(MAKE_DIRECTORY ${scratch})
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
                         PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "TMPDIR=${scratch}")
endfunction()
