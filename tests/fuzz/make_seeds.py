#!/usr/bin/env python3
"""tests/fuzz/make_seeds.py — (re)writes the seed inputs of the fuzz targets into their <name>_regressions/
folders from the project's own real inputs: expressions and number cells from the worksheets and the
unit tests, the worksheet files themselves, answers from tests/data/golden/verdicts.jsonl, and the
long chains (30,000 terms of '+', '*', '-', and a product of 30,000 factors) that once overflowed the
parser's stack. Seeds are named seed_*; inputs that crashed a target (crash-*) are kept by hand.
Run from anywhere: python3 tests/fuzz/make_seeds.py"""
import glob
import json
import os
import re

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))


def folder(name):
    d = os.path.join(here, name + "_fuzz_regressions")
    os.makedirs(d, exist_ok=True)
    for f in glob.glob(os.path.join(d, "seed_*")):
        os.remove(f)
    return d


def write(d, name, data):
    with open(os.path.join(d, "seed_" + name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("utf-8"))


sheets = sorted(p for p in glob.glob(os.path.join(root, "worksheets", "*.json")) if not p.endswith("index.json"))
sheet_json = {os.path.basename(p)[:-5]: json.load(open(p, encoding="utf-8")) for p in sheets}

# every string in the worksheets that is an expression or a number (answers, figures, mistakes, factors)
exprs = set()
def strings(j, key=""):
    if isinstance(j, dict):
        for k, v in j.items():
            yield from strings(v, k)
    elif isinstance(j, list):
        for v in j:
            yield from strings(v, key)
    elif isinstance(j, str):
        yield key, j
for j in sheet_json.values():
    for key, s in strings(j):
        if key in ("answer", "first", "then", "start", "factors", "shortcuts", "expression", "of", "m", "target") and len(s) < 200:
            exprs.add(s)
test_text = open(os.path.join(root, "tests", "core", "expr_test.cpp"), encoding="utf-8").read()
for m in re.finditer(r'(?:ev|eval_transform|eval_number|expect_error|expect_eval_error|expect_num_error|normalize_transform)\("((?:[^"\\]|\\.)*)"', test_text):
    exprs.add(m.group(1).encode().decode("unicode_escape").encode("latin-1").decode("utf-8", "replace"))

n = 30000
chains = {
    "chain_plus": "+".join(["1"] * n),
    "chain_times": "*".join(["1"] * n),
    "chain_minus": "-".join(["1"] * n),
    "chain_unary_minus": "-" * n + "1",
    "chain_parens": "(" * n + "1" + ")" * n,
}
product_chain = "*".join(["T(1,0)"] * 10000)   # 70 KB: below the targets' input cap

d = folder("expr")
for i, e in enumerate(sorted(exprs)):
    write(d, "%03d" % i, e)
for k, v in chains.items():
    write(d, k, v)
write(d, "chain_product", product_chain)
write(d, "chain_juxtaposed", " ".join(["S(2)"] * 10000))
write(d, "chain_inv", "inv(" * 10000 + "I" + ")" * 10000)
# at the expression limits (expr.hpp: kMaxExprChars 4096, kMaxExprNodes 1000, kMaxExprDepth 200,
# kMaxExprNesting 100): just below, at and just above each
for terms in (199, 200, 201, 202):
    for op in "+*-":
        write(d, "limit_%s_%d" % ({"+": "plus", "*": "times", "-": "minus"}[op], terms), op.join(["1"] * terms))
    write(d, "limit_product_%d" % terms, " ".join(["R(1)"] * terms))
for depth in (99, 100, 101):
    write(d, "limit_nesting_%d" % depth, "(" * depth + "1" + ")" * depth)
    write(d, "limit_inv_%d" % depth, "inv(" * depth + "S(2)" + ")" * depth)
write(d, "limit_chars_4096", "1" + " " * 4094 + "1")
write(d, "limit_chars_4097", "1" + " " * 4095 + "1")

d = folder("cells")
cells = ["2", "0", "3", "1/2", "sqrt(2)/2", "cos(45)", "-sin(30)", "1e-3", "pi/4", " 2 ", "", "1/0", "sqrt(-1)", "1e308*10"]
write(d, "grid_text", "|".join(cells[:9]))
write(d, "grid_errors", "|".join(cells[5:]))
write(d, "grid_json", json.dumps([["2", "0", "3"], ["0", "2", "1"], [0, 0, 1]]))
write(d, "grid_json_bad", '[["2", null, true], [1e400, "x"], {}]')
for k, v in chains.items():
    write(d, k, v)

d = folder("worksheet")
for name, p in zip(sheet_json, sheets):
    write(d, name, open(p, "rb").read())
long_sheet = json.loads(json.dumps(sheet_json["composition"]))
for s in long_sheet["steps"]:
    if isinstance(s.get("answer"), str):
        s["answer"] = "*".join(["T(tx,ty)"] * 2000)
        break
long_sheet["intro"] = "{{= " + "+".join(["1"] * 20000) + "}}"
write(d, "long_chains", json.dumps(long_sheet))

# check: 4 selector bytes (sheet, variant, step + 1, attempts) then the answer JSON; one seed per
# (sheet, step) of the golden verdicts and answer kind (the checker takes up to a second per answer
# under ASan on a busy machine: few seeds keep the start-up of fuzz.check_fuzz short)
d = folder("check")
order = ["classes", "composition", "four-points", "homogeneous", "ifs", "inverses", "rotate-about-point",
         "what-is-a-transformation"]   # check_fuzz.cpp's kSheets
seen = set()
for line in open(os.path.join(root, "tests", "data", "golden", "verdicts.jsonl"), encoding="utf-8"):
    g = json.loads(line)
    key = (g["sheet"], g["step"], tuple(sorted(g["answer"])))
    if key in seen or g["sheet"] not in order:
        continue
    seen.add(key)
    head = bytes([order.index(g["sheet"]), g["variant"], g["step"] + 1, g["attempts"]])
    write(d, "%s_%d_%s" % (g["sheet"], g["step"], re.sub(r"[^a-z0-9]+", "-", g["label"].split(":")[0].lower())),
          head + json.dumps(g["answer"]).encode())
write(d, "long_cells", bytes([1, 1, 1, 0]) + json.dumps({"cells": [["+".join(["1"] * 10000), "0", "0"], ["0", "1", "0"], ["0", "0", "1"]]}).encode())
write(d, "long_expression", bytes([1, 1, 2, 0]) + json.dumps({"expression": "*".join(["T(1,0)"] * 5000)}).encode())

d = folder("solve")
write(d, "affine", "0,0->3,1\n1,0->5,1\n0,1->3,3")
write(d, "projective", "0,0->0,0\n1,0->2,0\n1,1->2,2\n0,1->0,1")
write(d, "expressions", "sqrt(2)/2,cos(45)->1,2\n(1+2),3->4,5\n-1,-1->0,0")
write(d, "collinear", "0,0->0,0\n1,1->1,1\n2,2->2,2")
write(d, "bad", "0,0->\n1,0->5,1")
write(d, "json_affine", "[[0,0,3,1],[1,0,5,1],[0,1,3,3]]")
write(d, "json_bad", '[[0,0,3],[1,0,5,1e400],[0,1,"3",3],[]]')
write(d, "long_chain", "+".join(["1"] * 20000) + ",0->0,0\n1,0->1,0\n0,1->0,1")
print("seeds written")
