"""CTest's paraview.opens_trajectory (label engine): ParaView opens a run.

    python3 check_open.py DEMBENCH CASE WORK_DIR

Runs CASE on reference_dem with DEMBENCH into WORK_DIR/run/traj.h5 (the
writer adds traj.xdmf), moves the folder, so that only a sidecar that names
its .h5 relatively still opens, reads the particle and frame counts and the
last frame's first position from the .h5 with h5py, then has pvbatch run
open_trajectory.py on the moved sidecar (on an Xvfb server of its own when
there is no X display: Debian's ParaView renders through X only). Prints how long pvbatch
took. Exit 0: every check held; 77: ParaView is not installed (CTest reports
a skip; under CI=true that is a failure instead: CI installs it); 1: failed.
"""
import os
import shutil
import subprocess
import sys
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77


def missing(what):
    if os.environ.get("CI") == "true":
        sys.exit("check_open.py: {}; CI must have it (scripts/setup.sh installs it).".format(what))
    print("check_open.py: skipped: {}.".format(what))
    sys.exit(SKIP)


def main(dembench, case, work):
    pvbatch = shutil.which("pvbatch")
    if pvbatch is None:
        missing("pvbatch is not on PATH (Debian package paraview)")
    server = None
    if not os.environ.get("DISPLAY"):
        if shutil.which("Xvfb") is None:
            missing("there is no X display and no Xvfb (Debian package xvfb), "
                    "and Debian's pvbatch renders through X")
        server = start_xvfb()

    shutil.rmtree(work, ignore_errors=True)
    run_dir, moved = os.path.join(work, "run"), os.path.join(work, "moved")
    os.makedirs(run_dir)
    subprocess.run([dembench, "run", case, "--engine", "reference", "-o",
                    os.path.join(run_dir, "traj.h5")], check=True)
    os.rename(run_dir, moved)
    h5, xdmf = os.path.join(moved, "traj.h5"), os.path.join(moved, "traj.xdmf")
    if not os.path.isfile(xdmf):
        sys.exit("check_open.py: the writer left no sidecar {}.".format(xdmf))
    with h5py.File(h5, "r") as f:
        particles = f["/particles/id"].shape[0]
        frames = f["/frames/time"].shape[0]
        first = f["/frames/position"][frames - 1, 0, :]

    png = os.path.join(work, "last_frame.png")
    start = time.monotonic()
    command = [pvbatch, os.path.join(HERE, "open_trajectory.py"), xdmf, str(particles),
               str(frames)] + ["{:.17g}".format(c) for c in first] + [png]
    try:
        r = subprocess.run(command)
        # 1 is a failed check; anything else is pvbatch dying on its own (it
        # aborts now and then when its X window cannot be set up under load):
        # one more try, said aloud.
        if r.returncode not in (0, 1):
            print("check_open.py: pvbatch ended with status {}; trying once more".format(r.returncode))
            r = subprocess.run(command)
    finally:
        if server is not None:
            server.terminate()
            server.wait()
    print("check_open.py: pvbatch took {:.1f} s for {} particles and {} frames".format(
        time.monotonic() - start, particles, frames))
    return r.returncode


def start_xvfb():
    """An X server of this test's own, on a display it picks and reports once it
    accepts clients (-displayfd): xvfb-run -a only guesses a free display and
    waits a fixed time, and under load pvbatch then finds no server."""
    read_end, write_end = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "640x480x24",
                               "-nolisten", "tcp"], pass_fds=(write_end,),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    with os.fdopen(read_end) as f:
        display = f.readline().strip()
    if not display:
        server.kill()
        sys.exit("check_open.py: Xvfb did not start.")
    os.environ["DISPLAY"] = ":" + display
    return server


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: python3 check_open.py DEMBENCH CASE WORK_DIR")
    sys.exit(main(*sys.argv[1:]))
