#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "pdamp/core/error.hpp"
#include "pdamp/modal/modal_basis.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

class BasisFile : public ::testing::Test {
  protected:
    void SetUp() override {
        m_dir =
            fs::temp_directory_path() /
            ("pdamp_basis_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    static ModalBasis sample(bool with_full) {
        ModalBasis basis;
        basis.hash_key = "plate.length=0x1.999999999999ap-2\nmodes.count=4\n";
        basis.content_hash = fnv1a64(basis.hash_key);
        basis.eigenvalues = VecX::LinSpaced(4, 1.0e5, 4.0e6);
        basis.frequencies_hz = basis.eigenvalues.cwiseSqrt() / 6.283185307179586;
        basis.modal_mass_center_kg = VecX::LinSpaced(4, 0.1, 0.7);
        basis.k1_n_per_m = 42000.0;
        basis.m1_kg = 0.123;
        basis.plate_mass_kg = 0.952;
        basis.container_mass_kg = 0.06;
        basis.shift = -39.47;
        basis.nodes = 12005;
        basis.dofs = 33000;
        basis.elements = 6912;
        basis.container = MatX::Random(6, 4);
        basis.container_reference = Vec3(1e-4, -2e-4, -0.0025);
        basis.impact = MatX::Random(3, 4);
        basis.sensor = MatX::Random(3, 4);
        if (with_full) {
            basis.full = MatX::Random(50, 4);
        }
        return basis;
    }

    static std::string bytes_of(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    static void write_bytes(const fs::path& path, const std::string& bytes) {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << bytes;
    }

    fs::path m_dir;
};

TEST_F(BasisFile, RoundTripIsExact) {
    for (const bool with_full : {false, true}) {
        const ModalBasis basis = sample(with_full);
        const fs::path path = m_dir / "basis.bin";
        write_basis_file(path, basis);
        const BasisReadResult read = read_basis_file(path, basis.content_hash);
        ASSERT_EQ(read.status, BasisStatus::ok) << read.reason;
        const ModalBasis& back = *read.basis;
        EXPECT_EQ(back.content_hash, basis.content_hash);
        EXPECT_EQ(back.hash_key, basis.hash_key);
        EXPECT_EQ(back.eigenvalues, basis.eigenvalues);
        EXPECT_EQ(back.frequencies_hz, basis.frequencies_hz);
        EXPECT_EQ(back.modal_mass_center_kg, basis.modal_mass_center_kg);
        EXPECT_EQ(back.k1_n_per_m, basis.k1_n_per_m);
        EXPECT_EQ(back.m1_kg, basis.m1_kg);
        EXPECT_EQ(back.plate_mass_kg, basis.plate_mass_kg);
        EXPECT_EQ(back.container_mass_kg, basis.container_mass_kg);
        EXPECT_EQ(back.shift, basis.shift);
        EXPECT_EQ(back.nodes, basis.nodes);
        EXPECT_EQ(back.dofs, basis.dofs);
        EXPECT_EQ(back.elements, basis.elements);
        EXPECT_EQ(back.container, basis.container);
        EXPECT_EQ(back.container_reference, basis.container_reference);
        EXPECT_EQ(back.impact, basis.impact);
        EXPECT_EQ(back.sensor, basis.sensor);
        EXPECT_EQ(back.full, basis.full);
    }
}

TEST_F(BasisFile, WithoutContainerHasNoContainerBlock) {
    ModalBasis basis = sample(false);
    basis.container.resize(0, 0);
    write_basis_file(m_dir / "b.bin", basis);
    const BasisReadResult read = read_basis_file(m_dir / "b.bin");
    ASSERT_EQ(read.status, BasisStatus::ok) << read.reason;
    EXPECT_EQ(read.basis->container.size(), 0);
}

TEST_F(BasisFile, OtherHashIsStaleNotACrash) {
    const ModalBasis basis = sample(false);
    write_basis_file(m_dir / "b.bin", basis);
    const BasisReadResult read = read_basis_file(m_dir / "b.bin", basis.content_hash ^ 1U);
    EXPECT_EQ(read.status, BasisStatus::stale);
    EXPECT_FALSE(read.basis.has_value());
    EXPECT_NE(read.reason.find(hash_hex(basis.content_hash)), std::string::npos) << read.reason;
}

TEST_F(BasisFile, DamagedTruncatedForeignAndMissingFilesAreReported) {
    const ModalBasis basis = sample(true);
    const fs::path path = m_dir / "b.bin";
    write_basis_file(path, basis);
    const std::string good = bytes_of(path);

    std::string flipped = good;
    flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
    write_bytes(path, flipped);
    EXPECT_EQ(read_basis_file(path, basis.content_hash).status, BasisStatus::corrupt);

    write_bytes(path, good.substr(0, good.size() - 100));
    EXPECT_EQ(read_basis_file(path, basis.content_hash).status, BasisStatus::corrupt);

    std::string other_version = good;
    other_version[8] = 2;
    write_bytes(path, other_version);
    EXPECT_EQ(read_basis_file(path, basis.content_hash).status, BasisStatus::other_version);

    write_bytes(path, "modes: 1, 2, 3\n");
    EXPECT_EQ(read_basis_file(path).status, BasisStatus::not_a_basis_file);

    EXPECT_EQ(read_basis_file(m_dir / "absent.bin").status, BasisStatus::missing);
}

TEST_F(BasisFile, InconsistentBasisIsRefusedOnWrite) {
    ModalBasis basis = sample(false);
    basis.impact = MatX::Random(3, 3);
    EXPECT_THROW(write_basis_file(m_dir / "b.bin", basis), RunError);
}

TEST(Fnv1a, MatchesTheReferenceValues) {
    // Test vectors of the FNV reference code (Landon Curt Noll's test suite).
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
    EXPECT_EQ(hash_hex(0x85944171f73967e8ULL), "85944171f73967e8");
}

}  // namespace
}  // namespace pdamp
