#include <string>

#include <gtest/gtest.h>

#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

TEST(Verify, PassingCheckDoesNotBuildItsMessage) {
    int built = 0;
    const auto message = [&built] {
        ++built;
        return std::string("never");
    };
    PDAMP_VERIFY(1 + 1 == 2, message());
    EXPECT_EQ(built, 0);
}

TEST(Verify, FailingCheckIsAnInternalErrorNamingWhereAndWhat) {
    try {
        PDAMP_VERIFY(2 < 1, "two is not below one");
        FAIL() << "PDAMP_VERIFY let a false condition through";
    } catch (const InputError&) {
        FAIL() << "a broken invariant reported as bad input";
    } catch (const InternalError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("tests/unit/core/test_error.cpp:"), std::string::npos) << what;
        EXPECT_NE(what.find("2 < 1"), std::string::npos) << what;
        EXPECT_NE(what.find("two is not below one"), std::string::npos) << what;
        EXPECT_NE(what.find("a bug in pdamp"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace pdamp
