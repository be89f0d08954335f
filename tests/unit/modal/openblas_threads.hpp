#pragma once
// OpenBLAS's thread count, read and set at run time (the tests that check a result does not
// depend on it); absent when the BLAS is not OpenBLAS.

#include <dlfcn.h>

namespace pdamp::test {

struct OpenBlasThreads {
    using Get = int (*)();
    using Set = void (*)(int);
    Get get = reinterpret_cast<Get>(::dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    Set set = reinterpret_cast<Set>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));

    [[nodiscard]] bool available() const { return get != nullptr && set != nullptr; }
    /// The most threads OpenBLAS will run here (it caps a request at the cores it sees).
    [[nodiscard]] int most() const {
        const int before = get();
        set(64);
        const int most = get();
        set(before);
        return most;
    }
};

}  // namespace pdamp::test
