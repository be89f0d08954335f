#include "pdamp/modal/sparse_cholesky.hpp"

#include <algorithm>
#include <chrono>
#include <dlfcn.h>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <cholmod.h>

#include "pdamp/core/error.hpp"
#include "pdamp/core/timing.hpp"

namespace pdamp {

namespace {

using Clock = std::chrono::steady_clock;

std::string ordering_name(int ordering) {
    switch (ordering) {
        case CHOLMOD_NATURAL:
            return "natural";
        case CHOLMOD_GIVEN:
            return "given";
        case CHOLMOD_AMD:
            return "amd";
        case CHOLMOD_METIS:
            return "metis";
        case CHOLMOD_NESDIS:
            return "nesdis";
        case CHOLMOD_COLAMD:
            return "colamd";
        case CHOLMOD_POSTORDERED:
            return "postordered";
        default:
            return "unknown";
    }
}

}  // namespace

struct SparseCholesky::Impl {
    cholmod_common common{};
    cholmod_factor* factor = nullptr;
    cholmod_dense* x = nullptr;  // solve2's reusable output and workspaces
    cholmod_dense* y = nullptr;
    cholmod_dense* e = nullptr;
    bool numeric = false;
    CholeskyStats stats;
    std::vector<int> outer, inner;  // the analysed lower-triangle pattern

    explicit Impl(CholeskyOrdering ordering) {
        cholmod_start(&common);
        common.print = 0;  // errors become RunErrors with our own message
        common.error_handler = nullptr;
        common.supernodal = CHOLMOD_SUPERNODAL;
        common.final_ll = 1;
        switch (ordering) {
            case CholeskyOrdering::automatic:
                break;
            case CholeskyOrdering::amd:
                common.nmethods = 1;
                common.method[0].ordering = CHOLMOD_AMD;
                break;
            case CholeskyOrdering::metis:
                common.nmethods = 1;
                common.method[0].ordering = CHOLMOD_METIS;
                break;
            case CholeskyOrdering::nested_dissection:
                common.nmethods = 1;
                common.method[0].ordering = CHOLMOD_NESDIS;
                break;
        }
    }

    ~Impl() {
        free_workspace();
        if (factor != nullptr) {
            cholmod_free_factor(&factor, &common);
        }
        cholmod_finish(&common);
    }

    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    void free_workspace() {
        for (cholmod_dense** d : {&x, &y, &e}) {
            if (*d != nullptr) {
                cholmod_free_dense(d, &common);
            }
        }
    }

    // A view of the lower triangle of `a` (stype -1: CHOLMOD ignores the upper part).
    static cholmod_sparse view(const SpMat& a) {
        cholmod_sparse s{};
        s.nrow = static_cast<std::size_t>(a.rows());
        s.ncol = static_cast<std::size_t>(a.cols());
        s.nzmax = static_cast<std::size_t>(a.nonZeros());
        s.p = const_cast<int*>(a.outerIndexPtr());
        s.i = const_cast<int*>(a.innerIndexPtr());
        s.nz = nullptr;
        s.x = const_cast<Real*>(a.valuePtr());
        s.z = nullptr;
        s.stype = -1;
        s.itype = CHOLMOD_INT;
        s.xtype = CHOLMOD_REAL;
        s.dtype = CHOLMOD_DOUBLE;
        s.sorted = 1;
        s.packed = 1;
        return s;
    }

    static void check_input(const SpMat& a) {
        if (a.rows() != a.cols() || a.rows() == 0) {
            throw RunError("sparse Cholesky: the matrix must be square and non-empty (got " +
                           std::to_string(a.rows()) + " x " + std::to_string(a.cols()) + ")");
        }
        if (!a.isCompressed()) {
            throw RunError("sparse Cholesky: the matrix must be compressed (makeCompressed())");
        }
    }

    bool same_pattern(const SpMat& a) const {
        return factor != nullptr && static_cast<Index>(outer.size()) == a.outerSize() + 1 &&
               std::equal(outer.begin(), outer.end(), a.outerIndexPtr()) &&
               static_cast<Index>(inner.size()) == a.nonZeros() &&
               std::equal(inner.begin(), inner.end(), a.innerIndexPtr());
    }

    void analyse(const SpMat& a) {
        check_input(a);
        const auto start = Clock::now();
        if (factor != nullptr) {
            cholmod_free_factor(&factor, &common);
        }
        free_workspace();
        numeric = false;
        cholmod_sparse s = view(a);
        factor = cholmod_analyze(&s, &common);
        if (factor == nullptr || common.status < CHOLMOD_OK) {
            throw RunError("sparse Cholesky: CHOLMOD could not analyse the matrix (status " +
                           std::to_string(common.status) + ", out of memory?)");
        }
        outer.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1);
        inner.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
        stats = CholeskyStats{};
        stats.rows = a.rows();
        Index lower = 0;
        for (int j = 0; j < a.outerSize(); ++j) {
            for (int k = a.outerIndexPtr()[j]; k < a.outerIndexPtr()[j + 1]; ++k) {
                lower += a.innerIndexPtr()[k] >= j ? 1 : 0;
            }
        }
        stats.nnz_matrix = lower;
        stats.nnz_factor = static_cast<Index>(common.lnz);
        stats.flops = common.fl;
        stats.ordering = ordering_name(factor->ordering);
        stats.supernodal = factor->is_super != 0;
        stats.analyse_s = seconds_since(start);
    }

    void factorise(const SpMat& a) {
        check_input(a);
        if (!same_pattern(a)) {
            analyse(a);
        }
        const auto start = Clock::now();
        cholmod_sparse s = view(a);
        numeric = false;
        const BlasThreadLimit one_thread(1);  // the same bits whatever the core count
        const int ok = cholmod_factorize(&s, factor, &common);
        if (common.status == CHOLMOD_NOT_POSDEF) {
            throw RunError(
                "sparse Cholesky: the matrix is not positive definite (the factorisation broke "
                "down at column " +
                std::to_string(factor->minor) + " of " + std::to_string(a.rows()) +
                "). For a stiffness matrix K this means a missing constraint: a rigid-body "
                "motion is left free (check the clamped faces); for a shifted K - sigma M it "
                "means the shift sigma lies above the lowest eigenvalue (use a smaller or "
                "negative shift)");
        }
        if (ok == 0 || common.status < CHOLMOD_OK) {
            throw RunError("sparse Cholesky: CHOLMOD failed to factorise (status " +
                           std::to_string(common.status) + ", out of memory?)");
        }
        numeric = true;
        stats.nnz_factor = static_cast<Index>(common.lnz);
        stats.flops = common.fl;
        stats.supernodal = factor->is_super != 0;
        stats.factorise_s = seconds_since(start);
    }

    void solve(const Real* b, Real* out, Index columns) {
        if (!numeric) {
            throw RunError("sparse Cholesky: solve before a successful factorisation");
        }
        cholmod_dense rhs{};
        rhs.nrow = static_cast<std::size_t>(stats.rows);
        rhs.ncol = static_cast<std::size_t>(columns);
        rhs.nzmax = rhs.nrow * rhs.ncol;
        rhs.d = rhs.nrow;
        rhs.x = const_cast<Real*>(b);
        rhs.z = nullptr;
        rhs.xtype = CHOLMOD_REAL;
        rhs.dtype = CHOLMOD_DOUBLE;
        const BlasThreadLimit one_thread(1);  // the same bits whatever the core count
        if (cholmod_solve2(CHOLMOD_A, factor, &rhs, nullptr, &x, nullptr, &y, &e, &common) == 0) {
            throw RunError("sparse Cholesky: CHOLMOD's solve failed (status " +
                           std::to_string(common.status) + ")");
        }
        // x is (nrow x ncol) with leading dimension nrow.
        const Real* values = static_cast<const Real*>(x->x);
        std::copy(values, values + rhs.nrow * rhs.ncol, out);
    }
};

SparseCholesky::SparseCholesky(CholeskyOrdering ordering)
    : m_impl(std::make_unique<Impl>(ordering)) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::analyse(const SpMat& a) {
    m_impl->analyse(a);
}
void SparseCholesky::factorise(const SpMat& a) {
    m_impl->factorise(a);
}
bool SparseCholesky::factorised() const {
    return m_impl->numeric;
}
Index SparseCholesky::rows() const {
    return m_impl->stats.rows;
}
const CholeskyStats& SparseCholesky::stats() const {
    return m_impl->stats;
}

VecX SparseCholesky::solve(Eigen::Ref<const VecX> b) const {
    if (b.size() != rows()) {
        throw RunError("sparse Cholesky: right-hand side of size " + std::to_string(b.size()) +
                       " for a matrix of " + std::to_string(rows()) + " rows");
    }
    VecX x(b.size());
    m_impl->solve(b.data(), x.data(), 1);
    return x;
}

MatX SparseCholesky::solve_many(Eigen::Ref<const MatX> b) const {
    if (b.rows() != rows()) {
        throw RunError("sparse Cholesky: right-hand side of " + std::to_string(b.rows()) +
                       " rows for a matrix of " + std::to_string(rows()) + " rows");
    }
    const MatX packed = b;  // contiguous, leading dimension = rows
    MatX x(b.rows(), b.cols());
    if (b.cols() > 0) {
        m_impl->solve(packed.data(), x.data(), b.cols());
    }
    return x;
}

void SparseCholesky::solve(const Real* b, Real* x) const {
    m_impl->solve(b, x, 1);
}

namespace {

using GetThreads = int (*)();
using SetThreads = void (*)(int);

// Looked up once: every factorisation and solve takes a limit.
GetThreads openblas_get_threads() {
    static const auto get =
        reinterpret_cast<GetThreads>(::dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    return get;
}

SetThreads openblas_set_threads() {
    static const auto set =
        reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    return set;
}

}  // namespace

BlasThreadLimit::BlasThreadLimit(int threads) {
    const GetThreads get = openblas_get_threads();
    const SetThreads set = openblas_set_threads();
    if (get != nullptr && set != nullptr) {
        m_previous = get();
        if (threads < m_previous) {
            set(threads);
        } else {
            m_previous = 0;
        }
    }
}

BlasThreadLimit::~BlasThreadLimit() {
    if (m_previous > 0) {
        if (const SetThreads set = openblas_set_threads(); set != nullptr) {
            set(m_previous);
        }
    }
}

std::string loaded_blas() {
    std::set<std::string> libraries;
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line)) {
        const auto slash = line.find('/');
        if (slash == std::string::npos) {
            continue;
        }
        const std::string path = line.substr(slash);
        const std::string name = path.substr(path.rfind('/') + 1);
        if (name.find("blas") != std::string::npos || name.find("mkl") != std::string::npos ||
            name.find("blis") != std::string::npos) {
            libraries.insert(path);
        }
    }
    std::string text;
    using ConfigFunction = char* (*)();
    if (void* symbol = ::dlsym(RTLD_DEFAULT, "openblas_get_config"); symbol != nullptr) {
        text = reinterpret_cast<ConfigFunction>(symbol)();
    }
    std::string paths;
    for (const std::string& path : libraries) {
        paths += (paths.empty() ? "" : ", ") + path;
    }
    if (text.empty()) {
        text = paths.empty() ? "no BLAS loaded yet" : "not OpenBLAS";
    }
    return paths.empty() ? text : text + " (" + paths + ")";
}

}  // namespace pdamp
