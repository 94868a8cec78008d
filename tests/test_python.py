"""test_python.py: the Python module softdrop (python/softdrop) against the
command line: the numbers of solve, profile and sweep equal the CLI's
printed digits, ValueError carries the CLI's error line, a missed
tolerance warns (ToleranceWarning) and still returns the CLI's numbers.
Run by tests/test_python.sh with SOFTDROP (the CLI), SOFTDROP_LIBRARY and
PYTHONPATH set; prints "N passed, N failed, N skipped"."""
import json
import math
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np
import softdrop

# the threads as the command line sets them (OpenBLAS on one), so that the
# numbers compared with the CLI's below are the same to the last bit
softdrop.set_threads(0)

CLI = os.environ.get("SOFTDROP", "./src/softdrop")
passed = failed = skipped = 0


def check(cond, what):
    global passed, failed
    print(("ok  : " if cond else "FAIL: ") + what)
    if cond:
        passed += 1
    else:
        failed += 1


def cli(*args):
    p = subprocess.run([CLI] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cli_args(kw):
    a = []
    for k, v in kw.items():
        opt = "--" + k.replace("_", "-")
        if v is True:
            a.append(opt)
        else:
            a += [opt, str(v)]
    return a


SHORT = {"error_estimate", "rcond", "ferr"}  # printed with %.3g


def same_numbers(py, js, what):
    """every key of the CLI's JSON in py, in the same order, equal to its
    printed digits (timings aside)"""
    keys_ok = list(py.keys()) == [k for k in js.keys() if k != "status"]
    bad = []
    for k, v in js.items():
        if k.startswith("seconds") or k == "status":
            continue
        p = py.get(k)
        if isinstance(v, str):
            ok = p == v
        elif k in SHORT:
            ok = float("%.3g" % p) == v
        else:
            ok = p == v or (isinstance(p, float) and math.isnan(p) and math.isnan(v))
        if not ok:
            bad.append("%s: %r vs %r" % (k, p, v))
    check(keys_ok and not bad, "%s: %d keys as the CLI's JSON, equal to its digits%s"
          % (what, len(js), "" if keys_ok else " (key order differs)") +
          ("" if not bad else ": " + "; ".join(bad[:4])))


def cli_json(out):
    return json.loads(out.replace(": nan", ": NaN"))


scenes = [
    {},
    {"softness": 1e-3},
    {"geometry": "axi", "softness": 0.5},
    {"width": 0, "softness": 2},
    {"young": 60},
    {"fixed_volume": True, "softness": 0.2},
    {"softness": 0},
    {"nonlinear": True, "softness": 0.3, "width": 1e-3},
    {"gamma_ratio": 0.5, "softness": 100, "width": 0.01, "assembly": "sparse", "tol": 1e-6},
    {"method": "fft", "thickness": 0.1, "softness": 1, "width": 0.01, "tol": 1e-6},
    {"thickness": 0.1, "softness": 1e-2, "width": 0.01, "tol": 1e-6},
]

if "PACKAGE_VERSION" in os.environ:
    check(softdrop.version() == os.environ["PACKAGE_VERSION"],
          "softdrop.version() = %s, the package's" % softdrop.version())
else:
    skipped += 1
    print("skip: PACKAGE_VERSION not given (run by make check)")

for kw in scenes:
    rc, out, err = cli("solve", "--format", "json", *cli_args(kw))
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        py = softdrop.solve(**kw)
    check(rc == 0 and not w, "solve(%s): exit 0 and no warning, theta %.12f deg" % (kw, py["theta"]))
    if rc == 0:
        same_numbers(py, cli_json(out), "solve(%s)" % kw)

# profiles: the same points and values as `softdrop solve --profile`
with tempfile.TemporaryDirectory() as tmp:
    for kw in [{"softness": 1e-2}, {"geometry": "axi", "width": 0, "softness": 3, "tol": 1e-6},
               {"softness": 0}]:
        path = os.path.join(tmp, "p.txt")
        rc, out, err = cli("solve", "--profile", path, *cli_args(kw))
        rows = [l.split("\t") for l in open(path) if not l.startswith("#")]
        x = np.array([float(r[0]) for r in rows])
        h = np.array([float(r[1]) for r in rows])
        hp = np.array([float(r[2]) for r in rows])
        H = np.array([float("nan") if r[3].strip() == "-" else float(r[3]) for r in rows])
        p = softdrop.profile(**kw)
        n = len(rows)
        check(sorted(p) == ["H", "h", "hp", "x"] and
              all(isinstance(p[k], np.ndarray) and p[k].shape == (n,) and p[k].dtype == np.float64
                  for k in p), "profile(%s): four float arrays of shape (%d,)" % (kw, n))
        check(np.array_equal(p["x"], x) and np.array_equal(p["h"], h) and
              np.array_equal(p["hp"], hp) and np.array_equal(p["H"], H, equal_nan=True),
              "profile(%s): x, h, hp, H equal the CLI's table to its digits" % kw)
        wet = p["x"] <= 1
        check(np.all(np.isfinite(p["H"][wet])) and np.all(np.isnan(p["H"][~wet])),
              "profile(%s): H on the wet side only (%d of %d points)" % (kw, wet.sum(), n))
        r = softdrop.solve(**kw)
        i1 = int(np.argmin(abs(p["x"] - 1)))
        check(p["x"][i1] == 1.0 and abs(p["h"][i1] - r["h1"]) <= 1e-9 * abs(r["h1"]) + 1e-15 and
              abs(p["h"][0] - r["h0"]) <= 1e-9 * abs(r["h0"]) + 1e-15,
              "profile(%s): h(0) and h(1) are solve's h0 %.6e and h1 %.6e" % (kw, r["h0"], r["h1"]))

# sweep: the rows of `softdrop sweep --table jsonl`, in order
rc, out, err = cli("sweep", "--vary", "softness", "--from", "1e-3", "--to", "1", "--points", "3",
                   "--table", "jsonl", "--width", "0")
rows = [cli_json(l) for l in out.splitlines()]
vals = [r["softness"] for r in rows]
py = softdrop.sweep("softness", vals, width=0)
check(rc == 0 and len(py) == len(rows) == 3, "sweep: 3 rows as the CLI's (softness %s)" % vals)
for i, (a, b) in enumerate(zip(py, rows)):
    same_numbers(a, b, "sweep row %d" % (i + 1))
py2 = softdrop.sweep("gamma-ratio", [0.2, 0.05], softness=0.1)
one = softdrop.solve(gamma_ratio=0.05, softness=0.1)
check(py2[1]["theta"] == one["theta"] and py2[1]["gamma_ratio"] == 0.05,
      "sweep('gamma-ratio'): row 2 is solve(gamma_ratio=0.05)")

# bad input: ValueError with the CLI's one-line message (its "softdrop: " aside)
bad = [({"softness": -1}, ["solve"]), ({"softness": "abc"}, ["solve"]),
       ({"softness": float("nan")}, ["solve"]), ({"gamma_ratio": 0}, ["solve"]),
       ({"width": 0.5}, ["solve"]), ({"young": 200}, ["solve"]), ({"tol": 0}, ["solve"]),
       ({"geometry": "3d"}, ["solve"]), ({"assembly": "fast"}, ["solve"]),
       ({"method": "fft", "geometry": "axi"}, ["solve"]),
       ({"nonlinear": True, "method": "fft"}, ["solve"]),
       ({"thickness": 1e-5, "method": "fft"}, ["solve"]),
       ({"thickness": 0.1, "method": "fft", "geometry": "axi"}, ["solve"]),
       ({"nonlinear": "maybe"}, None), ({"colour": 1}, ["solve"])]
for kw, cmd in bad:
    if cmd is None:  # a scene-file value: the CLI's message of `nonlinear = maybe`
        with tempfile.NamedTemporaryFile("w", suffix=".scene", delete=False) as f:
            f.write("nonlinear = maybe\n")
        rc, out, err = cli("solve", "--scene", f.name)
        os.unlink(f.name)
        want = err.strip().replace("softdrop: ", "", 1).split(": ", 1)[-1]
    else:
        rc, out, err = cli(*(cmd + cli_args(kw)))
        want = err.strip().replace("softdrop: ", "", 1)
    try:
        softdrop.solve(**kw)
        got = None
    except ValueError as e:
        got = str(e)
    check(rc == 2 and got == want, "solve(%s) raises ValueError('%s')%s"
          % (kw, got, "" if got == want else " but the CLI says '%s' (exit %d)" % (want, rc)))

for args, call in [(["sweep", "--vary", "colour"], lambda: softdrop.sweep("colour", [1])),
                   (["sweep", "--vary", "softness", "--from", "1e-3", "--to", "-1", "--points", "2",
                     "--linear"], lambda: softdrop.sweep("softness", [1e-3, 1e-3 + (-1 - 1e-3) * 1.0]))]:
    rc, out, err = cli(*args)
    want = err.strip().replace("softdrop: ", "", 1)
    try:
        call()
        got = None
    except ValueError as e:
        got = str(e)
    check(rc == 2 and got == want, "%s: ValueError('%s')%s" % (" ".join(args), got,
          "" if got == want else " but the CLI says '%s'" % want))
try:
    softdrop.profile(method="fft", tol=1e-4, width=0.0)
    got = None
except ValueError as e:
    got = str(e)
check(got is not None and "--width" in got, "profile(method='fft', width=0) raises ValueError('%s')" % got)
# the Fourier method's profile: at x = 1 its h is the solve's h(1)
pf = softdrop.profile(method="fft", tol=1e-6, width=1e-2, softness=1e-2)
rf = softdrop.solve(method="fft", tol=1e-6, width=1e-2, softness=1e-2)
i1 = int(np.argmin(abs(pf["x"] - 1.0)))
check(pf["x"][i1] == 1.0 and abs(pf["h"][i1] - rf["h1"]) <= 1e-12 * abs(rf["h1"]),
      "profile(method='fft'): h(1) %.12g, the solve's %.12g" % (pf["h"][i1], rf["h1"]))

# a missed tolerance: a warning with the CLI's text, and the CLI's numbers
hard = {"method": "fft", "tol": 1e-4, "width": 0.05}  # the grid for 1e-4 gives 1.4e-4
rc, out, err = cli("solve", "--format", "json", *cli_args(hard))
with warnings.catch_warnings(record=True) as w:
    warnings.simplefilter("always")
    py = softdrop.solve(**hard)
want = err.strip().replace("softdrop: warning: ", "", 1)
tw = [x for x in w if issubclass(x.category, softdrop.ToleranceWarning)]
if rc == 0:
    skipped += 1
    print("skip: the hard scene met its tolerance here (no warning to check)")
else:
    check(rc == 1 and len(tw) == 1 and str(tw[0].message) == want,
          "missed tol: one ToleranceWarning('%s') as the CLI's warning" %
          (tw[0].message if tw else None))
    check(py["error_estimate"] > hard["tol"], "missed tol: the numbers are returned, error_estimate %.2e"
          % py["error_estimate"])
    same_numbers(py, cli_json(out), "missed tol: solve(%s)" % hard)
check(issubclass(softdrop.ToleranceWarning, Warning), "ToleranceWarning is a Warning")
for bad_n in (-1, 1025):
    try:
        softdrop.set_threads(bad_n)
        check(False, "set_threads(%d) refused" % bad_n)
    except ValueError as e:
        check("[0, 1024]" in str(e), "set_threads(%d) raises ValueError naming the range" % bad_n)

print("%d passed, %d failed, %d skipped" % (passed, failed, skipped))
sys.exit(1 if failed else 0)
