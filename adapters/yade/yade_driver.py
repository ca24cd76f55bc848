# dembench's YADE driver (adapters/yade/README.md explains the mapping).
#
# The C++ adapter writes a JSON parameter file (the case, the shared state and
# the protocol already reduced to numbers) and runs this script with it, either
# under Debian's /usr/bin/python3 importing YADE as a module (no TCP prompt or
# XMLRPC server is started that way) or, as a fallback, under `yade -x -n`.
# The script only realises the run; every decision about the physics is made
# in C++ so that one place (yade_script.cpp) documents it.
#
# Output: one HDF5 file with YADE's raw quantities (forces in YADE's sign
# convention, body data re-indexed to the state's particle rows); the C++
# converter maps it onto the common trajectory.  Any exception is written with
# its traceback to the error file named in the parameters, exit status 3.
#
# This file holds the parameters, the YADE import and the output helpers;
# yade_driver_run.py (the run itself and main) is appended to it when the
# driver is embedded (CMakeLists.txt), and the work folder gets the one
# script, yade_driver.py.
import json
import math
import os
import sys
import time
import traceback


def load_parameters():
    if len(sys.argv) < 2:
        raise RuntimeError("usage: yade_driver.py PARAMETERS.json")
    with open(sys.argv[1]) as f:
        return json.load(f)


def import_yade(params):
    # Under `yade -x` the module is already loaded; under plain python3 the
    # Debian package's module folder has to be put on the path first.
    if "yade" not in sys.modules:
        sys.path.insert(0, params["yade_module_dir"])
    import yade  # noqa: F401
    return yade


class H5Appender:
    """Extendible datasets, appended in row blocks. Rows are buffered and
    written a few megabytes at a time: one HDF5 resize per frame and dataset
    costs more than a small simulation step."""

    FLUSH_BYTES = 16 << 20

    def __init__(self, h5file, group):
        self.group = h5file.require_group(group)
        self.pending = {}
        self.pending_bytes = 0

    def append(self, name, array, dtype="f8"):
        import numpy as np
        array = np.asarray(array, dtype=dtype)
        self.pending.setdefault(name, []).append(array)
        self.pending_bytes += array.nbytes
        if self.pending_bytes > self.FLUSH_BYTES:
            self.flush()

    def flush(self):
        import numpy as np
        for name, blocks in self.pending.items():
            array = np.concatenate(blocks, axis=0)
            if name not in self.group:
                inner = 1
                for k in array.shape[1:]:
                    inner *= k
                # One frame per chunk for per-particle data, large chunks for
                # the small rows (contacts, times) that grow many at a time.
                chunk_rows = 1 if inner >= 1024 else 4096
                self.group.create_dataset(name, data=array, maxshape=(None,) + array.shape[1:],
                                          chunks=(chunk_rows,) + array.shape[1:])
                continue
            ds = self.group[name]
            start = ds.shape[0]
            ds.resize(start + array.shape[0], axis=0)
            if array.shape[0]:
                ds[start:] = array
        self.pending = {}
        self.pending_bytes = 0


class WallSums:
    """Per-step sums of the walls' contact forces over one sampling interval,
    so that a wall sample is the interval's mean force, not one step's.
    utils.sumForces loops in C++ (after a sync, as O.forces.f(id, sync=True)):
    about 8 us per component for 150 bodies, against 130 us for the three
    components from a Python loop over O.forces.f."""

    def __init__(self, yade, top_ids, bottom_ids):
        from yade import utils
        from yade.minieigenHP import Vector3
        self.sum_forces = utils.sumForces
        self.axes = (Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1))
        self.top_ids = list(top_ids)
        self.bottom_ids = list(bottom_ids)
        self.restart()

    def restart(self):
        self.top = [0.0, 0.0, 0.0]
        self.bottom = [0.0, 0.0, 0.0]
        self.steps = 0

    def add(self):
        s, axes = self.sum_forces, self.axes
        for ids, acc in ((self.top_ids, self.top), (self.bottom_ids, self.bottom)):
            if ids:
                acc[0] += s(ids, axes[0])
                acc[1] += s(ids, axes[1])
                acc[2] += s(ids, axes[2])
        self.steps += 1
