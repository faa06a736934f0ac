#!/usr/bin/env python3
"""numerics-figures.py BINARY — accuracy of `transformlab invert` against exact rational arithmetic.

For each condition number, random 3x3 matrices M = R1 * diag(1, c^-1/2, c^-1) * R2 (projective: every
entry non-zero) and affine ones [A t; 0 0 1] with cond(A) = c are inverted by the tool (--json, every
digit) and compared with the exact inverse of the same double matrix (fractions.Fraction). Prints the
largest relative error |X - M^-1|max / |M^-1|max and residual |M X - I|max over the samples.
Usage: python3 tools/numerics-figures.py build/src/cli/transformlab [samples per condition, default 20]
"""
import json, math, random, subprocess, sys
from fractions import Fraction as F

def rot3(rng):
    a, b, c = (rng.uniform(-math.pi, math.pi) for _ in range(3))
    def rx(t): return [[1, 0, 0], [0, math.cos(t), -math.sin(t)], [0, math.sin(t), math.cos(t)]]
    def rz(t): return [[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]]
    return mul(mul(rz(a), rx(b)), rz(c))

def mul(a, b): return [[sum(a[i][k] * b[k][j] for k in range(len(b))) for j in range(len(b[0]))] for i in range(len(a))]

def exact_inverse(m):
    n = 3
    a = [[F(m[i][j]) for j in range(n)] + [F(int(i == j)) for j in range(n)] for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(a[r][c]))
        a[c], a[p] = a[p], a[c]
        a[c] = [x / a[c][c] for x in a[c]]
        for r in range(n):
            if r != c:
                f = a[r][c]
                a[r] = [x - f * y for x, y in zip(a[r], a[c])]
    return [row[n:] for row in a]

def sample(rng, c, affine):
    if affine:
        r = rng.uniform(-math.pi, math.pi); s = rng.uniform(-math.pi, math.pi)
        R = lambda t: [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
        A = mul(mul(R(r), [[1, 0], [0, 1 / c]]), R(s))
        return [[A[0][0], A[0][1], rng.uniform(-10, 10)], [A[1][0], A[1][1], rng.uniform(-10, 10)], [0.0, 0.0, 1.0]]
    return mul(mul(rot3(rng), [[1, 0, 0], [0, c ** -0.5, 0], [0, 0, 1 / c]]), rot3(rng))

def main():
    binary = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    rng = random.Random(9)
    print("| condition | kind | largest relative error of M^-1 | largest |M X - I| |")
    print("|---|---|---|---|")
    for c in (1e2, 1e4, 1e6, 1e8):
        for affine in (False, True):
            worst_e = worst_r = 0.0
            for _ in range(n):
                m = sample(rng, c, affine)
                text = "[" + "; ".join(" ".join(repr(v) for v in row) for row in m) + "]"
                out = subprocess.run([binary, "invert", "--json", "--", text], capture_output=True, text=True)
                if out.returncode != 0:
                    print(f"refused at condition {c:g}: {out.stderr.strip()}"); continue
                x = json.loads(out.stdout)["matrix"]
                ex = exact_inverse(m)
                scale = max(abs(v) for row in ex for v in row)
                worst_e = max(worst_e, float(max(abs(F(x[i][j]) - ex[i][j]) for i in range(3) for j in range(3)) / scale))
                res = [[sum(F(m[i][k]) * F(x[k][j]) for k in range(3)) - (i == j) for j in range(3)] for i in range(3)]
                worst_r = max(worst_r, float(max(abs(v) for row in res for v in row)))
            print(f"| {c:.0e} | {'affine' if affine else 'projective'} | {worst_e:.1e} | {worst_r:.1e} |")

if __name__ == "__main__":
    main()
