// linalg.hpp — small dense linear algebra for the 2D core (internal): Gaussian elimination with partial
// pivoting on n x n systems (n <= 9), + - * / only, so native and wasm builds give the same bits.
#pragma once
#include <array>
#include <cmath>
#include <utility>

namespace tl::linalg {

// LU factors of an n x n matrix (T = double; tests instantiate long double for references) (row-major a[i][j]) with row pivoting; singular() when a pivot is exactly 0.
template <int N, class T = double>
struct Lu {
    std::array<std::array<T, N>, N> lu{};
    std::array<int, N> perm{};
    bool singular = false;

    explicit Lu(const std::array<std::array<T, N>, N>& a) : lu(a) {
        for (int i = 0; i < N; ++i) perm[i] = i;
        for (int k = 0; k < N; ++k) {
            int p = k;
            for (int i = k + 1; i < N; ++i)
                if (std::fabs(lu[i][k]) > std::fabs(lu[p][k])) p = i;
            if (lu[p][k] == 0) { singular = true; return; }
            std::swap(lu[p], lu[k]);
            std::swap(perm[p], perm[k]);
            for (int i = k + 1; i < N; ++i) {
                const T f = lu[i][k] / lu[k][k];
                lu[i][k] = f;
                for (int j = k + 1; j < N; ++j) lu[i][j] -= f * lu[k][j];
            }
        }
    }
    // x with A x = b (precondition: !singular)
    std::array<T, N> solve(const std::array<T, N>& b) const {
        std::array<T, N> x{};
        for (int i = 0; i < N; ++i) {
            T s = b[perm[i]];
            for (int j = 0; j < i; ++j) s -= lu[i][j] * x[j];
            x[i] = s;
        }
        for (int i = N - 1; i >= 0; --i) {
            T s = x[i];
            for (int j = i + 1; j < N; ++j) s -= lu[i][j] * x[j];
            x[i] = s / lu[i][i];
        }
        return x;
    }
};

// x with A x = b, then one step of iterative refinement (r = b - A x, x += A^-1 r). False when singular.
template <int N>
bool solve_refined(const std::array<std::array<double, N>, N>& a, const std::array<double, N>& b,
                   std::array<double, N>& x) {
    const Lu<N> f(a);
    if (f.singular) return false;
    x = f.solve(b);
    std::array<double, N> r{};
    for (int i = 0; i < N; ++i) {
        double s = b[i];
        for (int j = 0; j < N; ++j) s -= a[i][j] * x[j];
        r[i] = s;
    }
    const auto d = f.solve(r);
    for (int i = 0; i < N; ++i) x[i] += d[i];
    return true;
}

}  // namespace tl::linalg
