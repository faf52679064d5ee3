#!/usr/bin/python3
"""`cmake --install BUILD --prefix TMP` gives a self-contained blastsph:
TMP/bin/blastsph, its plotting helpers in TMP/share/blastsph/tools and the
cases in TMP/share/blastsph/cases; `blastsph version` works from there, and
the Sod case runs from there (outside the source and build trees, with no
BLASTSPH_TOOLS_DIR) with its plots written. With matplotlib hidden from
/usr/bin/python3 the same run still finishes (exit 0) with a warning per
plot instead of the PNGs.

    /usr/bin/python3 tests/install/test_install.py CMAKE_COMMAND BUILD_DIR
"""
import os
import subprocess
import sys
import tempfile


def main():
    cmake, build = sys.argv[1], sys.argv[2]
    failures = []

    def check(ok, msg):
        if not ok:
            failures.append(msg)
            print("FAIL: " + msg, flush=True)
        return ok

    env = dict(os.environ)
    env.pop("BLASTSPH_TOOLS_DIR", None)
    env["OMP_NUM_THREADS"] = env.get("OMP_NUM_THREADS", "1")
    with tempfile.TemporaryDirectory(prefix="blastsph-install-") as tmp:
        prefix = os.path.join(tmp, "prefix")
        p = subprocess.run([cmake, "--install", build, "--prefix", prefix], capture_output=True, text=True)
        if not check(p.returncode == 0, f"cmake --install failed ({p.returncode}): {p.stdout}{p.stderr}"):
            sys.exit(1)
        exe = os.path.join(prefix, "bin", "blastsph")
        share = os.path.join(prefix, "share", "blastsph")
        for path in (exe, os.path.join(share, "tools", "plot_csv.py"), os.path.join(share, "tools", "field_image.py"),
                     os.path.join(share, "cases", "sod", "case.toml"), os.path.join(share, "cases", "sod", "README.md")):
            check(os.path.isfile(path), f"not installed: {path}")
        check(os.access(exe, os.X_OK), f"{exe} is not executable")

        p = subprocess.run([exe, "version"], capture_output=True, text=True, cwd=tmp, env=env)
        check(p.returncode == 0 and "blastsph" in p.stdout, f"blastsph version: {p.returncode} {p.stdout!r} {p.stderr!r}")

        deck = os.path.join(share, "cases", "sod", "case.toml")
        has_mpl = subprocess.run(["/usr/bin/python3", "-c", "import matplotlib"], capture_output=True).returncode == 0
        out = os.path.join(tmp, "sod")
        p = subprocess.run([exe, "run", deck, "--scale", "0.5", "-o", out, "-q"], capture_output=True, text=True,
                           cwd=tmp, env=env, timeout=240)
        check(p.returncode == 0, f"run from the prefix: exit {p.returncode}: {p.stderr}")
        if has_mpl:
            for png in ("energy.png", "energy_error.png"):
                check(os.path.isfile(os.path.join(out, png)), f"run from the prefix: {png} not written: {p.stderr}")
            check("warning" not in p.stderr, f"run from the prefix: warnings: {p.stderr}")
        else:
            print("matplotlib missing for /usr/bin/python3: only the warning path is checked", flush=True)

        # matplotlib hidden: a package of that name whose import fails
        fake = os.path.join(tmp, "fake")
        os.makedirs(os.path.join(fake, "matplotlib"))
        with open(os.path.join(fake, "matplotlib", "__init__.py"), "w") as f:
            f.write("raise ImportError('matplotlib hidden by test_install.py')\n")
        env2 = dict(env, PYTHONPATH=fake)
        out2 = os.path.join(tmp, "sod-nompl")
        p = subprocess.run([exe, "run", deck, "--scale", "0.5", "-o", out2, "-q"], capture_output=True, text=True,
                           cwd=tmp, env=env2, timeout=240)
        check(p.returncode == 0, f"run without matplotlib: exit {p.returncode}: {p.stderr}")
        check("warning: plot" in p.stderr, f"run without matplotlib: no plot warning: {p.stderr!r}")
        check(not os.path.exists(os.path.join(out2, "energy.png")), "run without matplotlib: energy.png written")
        check(os.path.isfile(os.path.join(out2, "summary.json")), "run without matplotlib: no summary.json")

    if failures:
        print(f"test_install: {len(failures)} failure(s)")
        sys.exit(1)
    print("test_install: ok")


if __name__ == "__main__":
    main()
