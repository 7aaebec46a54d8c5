#!/usr/bin/env python3
"""Coefficients of the polynomial behind ddg::angleOf (src/core/angle.h).

On |z| <= tan(pi/8), atan(z) = z * g(z^2) with g(s) = atan(sqrt(s)) / sqrt(s). This interpolates g
at the Chebyshev nodes of [0, tan^2(pi/8)] in 60-digit decimal arithmetic (close to the minimax
polynomial), prints the coefficients c_0..c_{n-1} of g(s) = sum c_k s^k as C++ doubles, and the
largest relative error of the polynomial (exact coefficients, before rounding to double) on a fine
grid. Usage: python3 tools/atan_coefficients.py [n]   (n = 12 is what angle.h uses)
"""
import sys
from decimal import Decimal as D, getcontext

getcontext().prec = 60


def atan_series(z):
    # atan z = sum (-1)^k z^(2k+1) / (2k+1), fast for |z| <= 0.42
    term, total, k, z2 = z, D(0), 0, z * z
    while True:
        add = term / (2 * k + 1)
        if abs(add) < D(10) ** -58:
            return total
        total += add if k % 2 == 0 else -add
        term *= z2
        k += 1


def g(s):
    if s == 0:
        return D(1)
    r = s.sqrt()
    return atan_series(r) / r


def pi():
    # Machin: pi = 16 atan(1/5) - 4 atan(1/239)
    return 16 * atan_series(D(1) / 5) - 4 * atan_series(D(1) / 239)


def cos(x):
    term, total, k = D(1), D(0), 0
    while abs(term) > D(10) ** -58:
        total += term
        term *= -x * x / ((2 * k + 1) * (2 * k + 2))
        k += 1
    return total


def solve(a, b):
    n = len(b)
    for i in range(n):
        p = max(range(i, n), key=lambda r: abs(a[r][i]))
        a[i], a[p], b[i], b[p] = a[p], a[i], b[p], b[i]
        for r in range(i + 1, n):
            f = a[r][i] / a[i][i]
            for c in range(i, n):
                a[r][c] -= f * a[i][c]
            b[r] -= f * b[i]
    x = [D(0)] * n
    for i in reversed(range(n)):
        x[i] = (b[i] - sum(a[i][c] * x[c] for c in range(i + 1, n))) / a[i][i]
    return x


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 12
    S = (D(2).sqrt() - 1) ** 2  # tan^2(pi/8)
    PI = pi()
    nodes = [S / 2 * (1 - cos((2 * j + 1) * PI / (2 * n))) for j in range(n)]
    coeffs = solve([[s ** k for k in range(n)] for s in nodes], [g(s) for s in nodes])

    def poly(s):
        total = D(0)
        for c in reversed(coeffs):
            total = total * s + c
        return total

    worst = max(abs(poly(s) / g(s) - 1) for s in (S * i / 2000 for i in range(2001)))
    for k, c in enumerate(coeffs):
        print(f"{float(c):.17g},  // s^{k}")
    print(f"// largest relative error on [0, tan^2(pi/8)]: {float(worst):.3g}")


main()
