# Writes OUTPUT, the definition of pdamp_version(): `git describe` of SOURCE_DIR's checkout at
# build time ("0.1.0-g1a2b3c4" without a tag, "-dirty" with uncommitted changes), FALLBACK
# ("0.1.0-unknown") outside a git checkout. Run at every build; rewrites OUTPUT only when the
# text changes, so nothing recompiles while the checkout stays at one commit.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --tags --always --dirty
                OUTPUT_VARIABLE describe RESULT_VARIABLE status
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT status EQUAL 0 OR describe STREQUAL "")
    set(version "${FALLBACK}-unknown")
elseif(describe MATCHES "^[0-9a-f]+(-dirty)?$")
    set(version "${FALLBACK}-g${describe}")  # no tag: the version before the commit
else()
    set(version "${describe}")
endif()
set(content "// Written by cmake/WriteVersion.cmake at build time; not in the repository.
#include \"pdamp/core/version.hpp\"

std::string_view pdamp::pdamp_version() {
    return \"${version}\";
}
")
set(old "")
if(EXISTS "${OUTPUT}")
    file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL content)
    file(WRITE "${OUTPUT}" "${content}")
endif()
