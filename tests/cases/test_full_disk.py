#!/usr/bin/python3
"""A full disk during a run (issue 14; docs/checkpoint.md): simulated with a
file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored so that write(2) fails with
EFBIG as it would with ENOSPC) below the size of a checkpoint.

1. The Sod deck with checkpoint_every = 0.005 (--scale 2) runs without a
   limit and is stopped by SIGTERM after its first checkpoint: the signal
   writes a checkpoint of that early state.
2. A copy of that folder is restarted (--restart) under the limit: the next
   checkpoint cannot be written, so the run must stop with a non-zero exit
   and a message naming the checkpoint and the cause ("File too large"),
   without crashing (the HDF5 library once crashed at exit after a failed
   write), leave no checkpoint.h5.tmp, and leave checkpoint.h5 byte for byte
   as it was.
3. A snapshot (VTU) that cannot be written under a 4 kB limit: a non-zero
   exit naming the cause, no partial snapshot file left.
4. The intact checkpoint of 2 restarts without the limit and finishes.

    /usr/bin/python3 tests/cases/test_full_disk.py PATH_TO_BLASTSPH SOURCE_DIR
"""
import os
import resource
import shutil
import signal
import subprocess
import sys
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_testlib as lib  # noqa: E402


def run_limited(exe, args, limit, cwd):
    def preexec():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return subprocess.run([exe] + args, cwd=cwd, capture_output=True, text=True, timeout=300, preexec_fn=preexec)


def main():
    exe, src = lib.parse_args()
    chk = lib.Checker("test_full_disk")
    with open(os.path.join(src, "cases", "sod", "case.toml"), encoding="utf-8") as f:
        deck_text = f.read().replace("[output]", "[output]\ncheckpoint_every = 0.005\nplots = false\nvtu = false", 1)
    with lib.tempdir("full_disk") as tmp:
        deck = lib.write(os.path.join(tmp, "sod.toml"), deck_text)
        first = os.path.join(tmp, "first")
        # stopped by SIGTERM once its first periodic checkpoint exists: the
        # signal writes a checkpoint of that early state (docs/checkpoint.md)
        ck = os.path.join(first, "checkpoint.h5")
        proc = subprocess.Popen([exe, "run", deck, "-o", first, "-q", "--threads", "1", "--scale", "2"], cwd=tmp,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 120
        while not os.path.isfile(ck) and proc.poll() is None and time.time() < deadline:
            time.sleep(0.01)
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=120)
        if not chk.check(proc.returncode == 143 and os.path.isfile(ck),
                         f"first run, stopped by SIGTERM: exit {proc.returncode}, {err[-300:]!r}"):
            chk.finish()
        size = os.path.getsize(ck)
        full = os.path.join(tmp, "full")
        shutil.copytree(first, full)
        with open(ck, "rb") as f:
            before = f.read()
        limit = size // 2  # every checkpoint is larger; the records are smaller (no snapshots)
        p = run_limited(exe, ["run", "--restart", full, "-q", "--threads", "1"], limit, tmp)  # next one fails
        print(f"checkpoint {size} bytes, file-size limit {limit}: exit {p.returncode}; stderr tail: "
              f"{p.stderr.strip()[-400:]!r}")
        chk.check(p.returncode not in (0, -signal.SIGSEGV, -signal.SIGABRT) and p.returncode > 0,
                  f"restart under the limit: expected a non-zero exit status, got {p.returncode}")
        chk.check("checkpoint" in p.stderr and "File too large" in p.stderr,
                  f"the message must name the checkpoint and the cause: {p.stderr!r}")
        chk.check(not os.path.exists(os.path.join(full, "checkpoint.h5.tmp")), "checkpoint.h5.tmp left behind")
        with open(os.path.join(full, "checkpoint.h5"), "rb") as f:
            chk.check(f.read() == before, "checkpoint.h5 changed by the failed run")
        # a snapshot that cannot be written: the same clear error, no partial file
        vtu = os.path.join(tmp, "vtu")
        deck_vtu = lib.write(os.path.join(tmp, "sod_vtu.toml"), deck_text.replace("vtu = false", "vtu = true"))
        p2 = run_limited(exe, ["run", deck_vtu, "-o", vtu, "-q", "--threads", "1"], 4096, tmp)
        print(f"snapshots under a 4 kB limit: exit {p2.returncode}; {p2.stderr.strip()[-300:]!r}")
        chk.check(p2.returncode > 0 and "File too large" in p2.stderr,
                  f"snapshot under the limit: exit {p2.returncode}, stderr {p2.stderr!r}")
        left = [f for f in os.listdir(os.path.join(vtu, "particles")) if ".tmp" in f] \
            if os.path.isdir(os.path.join(vtu, "particles")) else []
        chk.check(not left, f"partial snapshot files left: {left}")
        p = lib.run(exe, ["run", "--restart", full, "-q", "--threads", "1"], cwd=tmp)
        chk.check(p.returncode == 0, f"restart of the intact checkpoint without the limit: {lib.describe(p)}")
        s = lib.read_json(os.path.join(full, "summary.json"))
        chk.check(s.get("status") == "finished", f"after the second restart: status {s.get('status')!r}")
    chk.finish()


if __name__ == "__main__":
    main()
