# The run itself: scene, loading, output, stages and main. Appended to
# yade_driver.py when the driver is embedded (CMakeLists.txt), so it uses
# that file's imports and helpers (H5Appender, WallSums, load_parameters,
# import_yade) and is not a script of its own.


class Run:
    def __init__(self, params, yade):
        from yade import O
        self.p = params
        self.yade = yade
        self.O = O
        self.particles = params["particles"]
        self.n = len(self.particles["kind"])
        self.body_of = [0] * self.n     # particle row -> YADE body id
        self.row_of = {}                # YADE body id -> particle row
        self.top_members = []
        self.bottom_ids = []
        self.intruder_ids = []
        self.flowing_ids = []           # bed + intruders
        self.clump_id = -1
        self.loop_seconds = 0.0
        self.steps = 0
        self.h5 = None
        self.contact_count = 0
        self.frame_count = 0
        self.wall_sums = None
        self.wall_sum_seconds = 0.0     # wall clock of the per-step wall sums

    # ------------------------------------------------------------------ scene
    def build(self):
        from yade import O, utils, FrictMat
        from yade.minieigenHP import Vector3, Matrix3
        p = self.p
        self.Vector3 = Vector3
        if p["periodic"]:
            O.periodic = True
            lx, ly, lz = p["cell"]
            O.cell.hSize = Matrix3(lx, 0, 0, 0, ly, 0, 0, 0, lz)
        mats = []
        for m in p["materials"]:
            mats.append(O.materials.append(FrictMat(
                young=m["young"], poisson=m["poisson"], density=m["density"],
                frictionAngle=math.atan(m["friction"]), label=m["name"])))
        top_spheres, top_rows = self.add_bodies(O, utils, mats)
        if top_spheres:
            self.clump_top_wall(O, top_spheres, top_rows)
        self.set_engines(O)

    def add_bodies(self, O, utils, mats):
        """Every body but the top wall, in state row order (body ids follow it);
        returns the top wall's spheres and rows, clumped afterwards."""
        p, pp, Vector3 = self.p, self.particles, self.Vector3
        masks = p["masks"]
        top_spheres = []
        top_rows = []
        for i in range(self.n):
            kind = pp["kind"][i]
            pos = Vector3(*pp["position"][i])
            r = pp["radius"][i]
            mat = mats[pp["material"][i]]
            if kind == 3:  # wall_top: one clump, appended below
                top_spheres.append(utils.sphere(pos, r, material=mat, mask=masks["wall_top"]))
                top_rows.append(i)
                continue
            fixed = kind == 2 or (p["mode"] == "collision" and i in p["fixed_rows"])
            mask = masks["wall_bottom"] if kind == 2 else masks["flowing"]
            b = utils.sphere(pos, r, material=mat, fixed=fixed, mask=mask)
            bid = O.bodies.append(b)
            body = O.bodies[bid]
            # The state carries per-particle densities; YADE's material density
            # only seeds the mass, so set mass and inertia from the state itself.
            mass = pp["density"][i] * 4.0 / 3.0 * math.pi * r ** 3
            body.state.mass = mass
            inertia = 0.4 * mass * r * r
            body.state.inertia = Vector3(inertia, inertia, inertia)
            if not fixed:
                body.state.vel = Vector3(*pp["velocity"][i])
                body.state.angVel = Vector3(*pp["angular_velocity"][i])
            self.body_of[i] = bid
            self.row_of[bid] = i
            if kind == 2:
                self.bottom_ids.append(bid)
            else:
                self.flowing_ids.append(bid)
                if kind == 1:
                    self.intruder_ids.append(bid)
        return top_spheres, top_rows

    def clump_top_wall(self, O, top_spheres, top_rows):
        pp, Vector3 = self.particles, self.Vector3
        cid, members = O.bodies.appendClumped(top_spheres)
        self.clump_id = cid
        self.top_members = list(members)
        for row, bid in zip(top_rows, members):
            self.body_of[row] = bid
            self.row_of[bid] = row
            r = pp["radius"][row]
            m = pp["density"][row] * 4.0 / 3.0 * math.pi * r ** 3
            O.bodies[bid].state.mass = m  # members keep their own mass (design §4 m*)
        wall = self.p["top_wall"]
        clump = O.bodies[cid]
        clump.state.mass = wall["mass"]
        clump.state.blockedDOFs = "xzXYZ"
        clump.state.vel = Vector3(wall["velocity"], 0, 0)
        clump.state.angVel = Vector3(0, 0, 0)

    def set_engines(self, O):
        from yade import (ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb, InteractionLoop,
                          Ig2_Sphere_Sphere_ScGeom, Ip2_FrictMat_FrictMat_MindlinPhys,
                          Law2_ScGeom_MindlinPhys_Mindlin, NewtonIntegrator)
        p = self.p
        collider = InsertionSortCollider([Bo1_Sphere_Aabb()], label="collider",
                                         avoidSelfInteractionMask=p["masks"]["avoid_self"])
        if p["verlet_distance"] > 0:
            collider.verletDist = p["verlet_distance"]
        e = p["restitution"]
        self.newton = NewtonIntegrator(gravity=(0, 0, 0), damping=0.0, label="newton")
        O.engines = [
            ForceResetter(),
            collider,
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom()],
                            [Ip2_FrictMat_FrictMat_MindlinPhys(en=e, es=e)],
                            [Law2_ScGeom_MindlinPhys_Mindlin()]),
            self.newton,
        ]
        O.dt = p["dt"]

    # --------------------------------------------------------------- loading
    def set_top_load(self, load):
        if self.clump_id >= 0:
            self.O.forces.setPermF(self.clump_id, self.Vector3(0, -load, 0))

    def freeze_top_wall(self):
        """Constant volume: the gap found at the end of the pre-shear is kept."""
        if self.clump_id < 0:
            return
        clump = self.O.bodies[self.clump_id]
        clump.state.blockedDOFs = "xyzXYZ"
        clump.state.vel = self.Vector3(self.p["top_wall"]["velocity"], 0, 0)
        self.O.forces.setPermF(self.clump_id, self.Vector3(0, 0, 0))

    def set_gravity(self, on):
        """Production gravity: F_y = -m a with the accelerations the C++ side
        took from derive() (one for bed particles, one for intruders)."""
        g = self.p["gravity"]
        intruders = set(self.intruder_ids)
        for bid in self.flowing_ids:
            a = g["intruder"] if bid in intruders else g["bed"]
            f = -self.O.bodies[bid].state.mass * a if on else 0.0
            self.O.forces.setPermF(bid, self.Vector3(0, f, 0))

    # ---------------------------------------------------------------- output
    def open_output(self):
        import h5py
        path = self.p["output"]["path"]
        self.h5 = h5py.File(path + ".partial", "w")
        self.frames = H5Appender(self.h5, "frames")
        self.contacts = H5Appender(self.h5, "contacts")
        self.walls = H5Appender(self.h5, "walls")
        self.contacts.append("offset", [0], dtype="i8")

    def wrap(self, pos):
        # x and z wrap into [0, L); y is left alone because the tall cell is
        # periodic in y too and folding it would move the bed.
        if not self.p["periodic"]:
            return pos
        lx, _, lz = self.p["cell"]
        return (pos[0] - lx * math.floor(pos[0] / lx), pos[1], pos[2] - lz * math.floor(pos[2] / lz))

    def write_frame(self, t):
        import numpy as np
        B = self.O.bodies
        pos = np.empty((self.n, 3))
        vel = np.empty((self.n, 3))
        ang = np.empty((self.n, 3))
        for row in range(self.n):
            s = B[self.body_of[row]].state
            p = s.pos
            pos[row] = self.wrap((p[0], p[1], p[2]))
            v = s.vel
            vel[row] = (v[0], v[1], v[2])
            w = s.angVel
            ang[row] = (w[0], w[1], w[2])
        self.frames.append("time", [t])
        self.frames.append("position", pos[None])
        self.frames.append("velocity", vel[None])
        self.frames.append("angular_velocity", ang[None])
        pairs, depth, fn, fs = [], [], [], []
        if self.p["output"]["contacts"]:
            rows = self.row_of
            for i in self.O.interactions:
                if not i.isReal:
                    continue
                d = i.geom.penetrationDepth
                if d <= 0:
                    continue
                pairs.append((rows[i.id1], rows[i.id2]))
                depth.append(d)
                n = i.phys.normalForce
                s = i.phys.shearForce
                fn.append((n[0], n[1], n[2]))
                fs.append((s[0], s[1], s[2]))
        c = len(pairs)
        self.contacts.append("id_pair", np.asarray(pairs, dtype="i8").reshape(c, 2), dtype="i8")
        self.contacts.append("penetration_depth", np.asarray(depth).reshape(c))
        self.contacts.append("normal_force", np.asarray(fn).reshape(c, 3))
        self.contacts.append("shear_force", np.asarray(fs).reshape(c, 3))
        self.contact_count += c
        self.contacts.append("offset", [self.contact_count], dtype="i8")
        self.frame_count += 1

    def write_walls(self, t):
        """One wall sample: the mean of the per-step wall forces summed by
        advance() since the previous sample (the interval's impulse over
        its duration), then the sums restart."""
        sums = self.wall_sums
        k = max(sums.steps, 1)
        top = [c / k for c in sums.top]
        bottom = [c / k for c in sums.bottom]
        sums.restart()
        centre = [0.0, 0.0, 0.0]
        if self.top_members:
            for bid in self.top_members:
                p = self.O.bodies[bid].state.pos
                centre[0] += p[0]
                centre[1] += p[1]
                centre[2] += p[2]
            centre = [c / len(self.top_members) for c in centre]
        self.walls.append("time", [t])
        self.walls.append("top_position", [centre])
        self.walls.append("top_force", [top])
        self.walls.append("bottom_force", [bottom])

    # ------------------------------------------------------------------- run
    def advance(self, n, sum_walls=False):
        # O.step() in a loop rather than O.run(n, True): the latter waits for
        # its worker thread by polling, about 40 ms per call on this machine,
        # while O.step() costs a few microseconds.
        step = self.O.step
        t0 = time.perf_counter()
        if sum_walls:
            # The forces of a step stay in O.forces until the next step's
            # ForceResetter: sum them after each step. Timed on its own, so
            # the loop time stays the engine's.
            add = self.wall_sums.add
            clock = time.perf_counter
            spent = 0.0
            for _ in range(n):
                step()
                t1 = clock()
                add()
                spent += clock() - t1
            self.wall_sum_seconds += spent
            self.loop_seconds -= spent
        else:
            for _ in range(n):
                step()
        self.loop_seconds += time.perf_counter() - t0
        self.steps += n

    def check_finite(self):
        for bid in self.flowing_ids:
            p = self.O.bodies[bid].state.pos
            if not (math.isfinite(p[0]) and math.isfinite(p[1]) and math.isfinite(p[2])):
                raise RuntimeError("blow-up: body %d (particle row %d) has a non-finite position "
                                   "at step %d" % (bid, self.row_of[bid], self.steps))

    def stop_reached(self, stage):
        stop = stage.get("stop_intruder_height", 0.0)
        if stop <= 0 or not self.intruder_ids:
            return False
        lowest = min(self.O.bodies[b].state.pos[1] for b in self.intruder_ids)
        return lowest < stop

    def progress(self, stage, t):
        path = self.p.get("progress_path")
        now = time.perf_counter()
        if not path or now - getattr(self, "last_progress", -1e9) < 1.0:
            return
        self.last_progress = now
        with open(path + ".tmp", "w") as f:
            json.dump({"stage": stage["name"], "time": t, "steps": self.steps,
                       "loop_seconds": self.loop_seconds}, f)
        os.replace(path + ".tmp", path)

    def execute(self):
        p = self.p
        out = p["output"]
        writing = out["write"]
        if writing:
            self.open_output()
        frame_every = out["frame_every"]
        wall_every = out["wall_every"]
        has_walls = bool(self.top_members or self.bottom_ids)
        budget = p["max_steps"] if p["max_steps"] > 0 else None
        t = 0.0
        dt = p["dt"]
        if writing and out.get("initial_frame"):
            self.write_frame(t)
        for stage in p["stages"]:
            if budget is not None and budget <= 0:
                break
            total = stage["steps"]
            if budget is not None:
                total = min(total, budget)
                budget -= total
            done = 0
            if self.steps == 0 and total > 0 and p["mode"] == "shear":
                # setPermF aborts until YADE's force container has seen one
                # step (and a step with dt = 0 trips the periodic collider's
                # bound check), so the run's first step goes without the
                # permanent forces.
                self.advance(1)
                done = 1
                t += dt
            # Output intervals count from the start of the stage that writes
            # (production), as reference_dem does; the loop timing counts
            # the stepping alone, never the output.
            self.set_gravity(stage["gravity"])
            if stage.get("top_load") is not None:
                self.set_top_load(stage["top_load"])
            if stage.get("freeze_top_wall"):
                self.freeze_top_wall()
            output = writing and stage.get("output", True)
            sum_walls = output and bool(wall_every) and has_walls
            if sum_walls:
                self.wall_sums = WallSums(self.yade, self.top_members, self.bottom_ids)
            chunk = math.gcd(frame_every, wall_every) if output else 0
            if chunk <= 0:
                chunk = max(1, min(total, p.get("progress_every", total) or total))
            while done < total:
                n = min(chunk, total - done)
                self.advance(n, sum_walls)
                done += n
                t += n * dt
                self.check_finite()
                if output:
                    if wall_every and done % wall_every == 0 and has_walls:
                        self.write_walls(t)
                    if frame_every and done % frame_every == 0:
                        self.write_frame(t)
                self.progress(stage, t)
                if self.stop_reached(stage):
                    break
            if output and not frame_every:
                self.write_frame(t)
            if self.stop_reached(stage):
                break

    def finish(self, startup_seconds):
        summary = {
            "yade_version": str(self.yade.config.version),
            "threads": int(self.O.numThreads),
            "steps": self.steps,
            "dt": self.p["dt"],
            "loop_seconds": self.loop_seconds,
            "startup_seconds": startup_seconds,
            "bodies": len(self.O.bodies),
            "wall_sum_seconds": self.wall_sum_seconds,
            # /walls forces are interval means (docs/trajectory_schema.md).
            "wall_force_sampling": "interval_mean",
        }
        if self.h5 is not None:
            for appender in (self.frames, self.contacts, self.walls):
                appender.flush()
            for k, v in summary.items():
                self.h5.attrs[k] = v
            self.h5.close()
            os.replace(self.p["output"]["path"] + ".partial", self.p["output"]["path"])
        with open(self.p["summary_path"] + ".tmp", "w") as f:
            json.dump(summary, f)
        os.replace(self.p["summary_path"] + ".tmp", self.p["summary_path"])


def main():
    t_start = time.perf_counter()
    params = load_parameters()
    try:
        yade = import_yade(params)
        run = Run(params, yade)
        run.build()
        startup = time.perf_counter() - t_start
        run.execute()
        run.finish(startup)
    except BaseException:
        text = traceback.format_exc()
        sys.stderr.write(text)
        with open(params["error_path"], "w") as f:
            f.write(text)
        sys.stderr.flush()
        os._exit(3)


main()
