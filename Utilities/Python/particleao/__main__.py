"""The ParticleAO command line: ``/usr/bin/python3 -m particleao <command> ...``.

  render FILE -o OUT.png --ao cone|ray|none   an image of the particles with ambient occlusion
  voxelize FILE -o OUT.vdb|OUT.vti   voxel density (and its pyramid, for .vdb) of a particle file
  bench FILE                         per-stage times of every method on this machine, as a table

Particle files are read by extension: .pdb .ent .pqr .gro .xyz .lammpstrj .dump, LAMMPS data
files (.data, .lmp, or named data.*), PDBx/mmCIF (.cif .pdbx .mmcif, gzipped too); and through
MDAnalysis a topology with a trajectory (render FILE TRAJECTORY: GRO/TPR/PSF/PDB/... with
XTC/TRR/DCD/NetCDF/...), or a .xtc .trr .dcd .nc alone with its topology beside it. render and
voxelize take --frames a:b[:step] (frame indices, b exclusive) or --time T, and write one file per
frame with -o out_%04d.png. Run ``python3 -m particleao <command> --help`` for options.
"""
import argparse
import os
import sys
import time


def _fail(message):
    print("particleao: error: " + message, file=sys.stderr)
    sys.exit(2)


# Read through MDAnalysis (particleao.TrajectoryReader): trajectories without topology, and
# topologies that only MDAnalysis reads; any FILE given with a TRAJECTORY.
TRAJECTORY_ONLY = (".xtc", ".trr", ".dcd", ".nc", ".ncdf")
MDANALYSIS_TOPOLOGIES = (".tpr", ".psf", ".prmtop", ".parm7")


def reader_for(path, trajectory=None):
    """The ParticleAO reader for a file name (and a trajectory), or a clear error."""
    import particleao
    name = os.path.basename(path).lower()
    ext = os.path.splitext(name[:-3] if name.endswith(".gz") else name)[1]
    if trajectory is not None or ext in TRAJECTORY_ONLY + MDANALYSIS_TOPOLOGIES:
        for f in (path, trajectory):
            if f is not None and not os.path.isfile(f):
                _fail("no such file: '%s'" % f)
        reader = particleao.TrajectoryReader()
        reader.SetFileName(path)
        reader.SetTrajectoryFileName(trajectory)
        return reader
    table = {".pdb": "vtkParticlePDBReader", ".ent": "vtkParticlePDBReader",
             ".cif": "vtkParticleMMCIFReader", ".pdbx": "vtkParticleMMCIFReader",
             ".mmcif": "vtkParticleMMCIFReader",
             ".pqr": "vtkParticlePQRReader", ".gro": "vtkParticleGROReader",
             ".xyz": "vtkParticleXYZReader", ".lammpstrj": "vtkParticleLAMMPSDumpReader",
             ".dump": "vtkParticleLAMMPSDumpReader", ".data": "vtkParticleLAMMPSDataReader",
             ".lmp": "vtkParticleLAMMPSDataReader"}
    cls = table.get(ext)
    if cls is None and name.startswith("data."):
        cls = "vtkParticleLAMMPSDataReader"
    if cls is None and name.startswith("dump."):
        cls = "vtkParticleLAMMPSDumpReader"
    if cls is None:
        _fail("cannot tell the format of '%s' from its name; known: %s, and LAMMPS data.* / dump.*; "
              "through MDAnalysis: %s, or FILE TRAJECTORY"
              % (path, " ".join(sorted(table)), " ".join(TRAJECTORY_ONLY + MDANALYSIS_TOPOLOGIES)))
    if not os.path.isfile(path):
        _fail("no such file: '%s'" % path)
    reader = getattr(particleao, cls)()
    reader.SetFileName(path)
    return reader


class _Errors:
    """Collects a VTK object's error messages instead of printing them."""

    def __init__(self, obj):
        import vtk
        self.messages = []

        def on_error(caller, event, calldata):
            self.messages.append(str(calldata).split("): ", 1)[-1].strip())
        on_error.CallDataType = vtk.VTK_STRING
        obj.AddObserver("ErrorEvent", on_error)


def _progress(label):
    """A one-line progress bar on stderr for a VTK algorithm's ProgressEvent."""
    def show(caller, event):
        done = caller.GetProgress()
        bar = "#" * int(30 * done)
        sys.stderr.write("\r%-12s [%-30s] %3d%%" % (label, bar, 100 * done))
        if done >= 1.0:
            sys.stderr.write("\n")
        sys.stderr.flush()
    return show


def read(path, time_step=None):
    reader = reader_for(path)
    errors = _Errors(reader)
    reader.UpdateInformation()
    if time_step is not None:
        reader.UpdateTimeStep(time_step)
    else:
        reader.Update()
    if errors.messages:
        _fail(errors.messages[0])
    return reader


def _times_text(times):
    shown = ", ".join("%g" % t for t in times[:12])
    return shown + (", ... (%d times, the last %g)" % (len(times), times[-1]) if len(times) > 12 else "")


def _parse_frames(text):
    """'a:b[:step]' -> slice (a Python slice of frame indices: b exclusive, parts may be empty)."""
    parts = text.split(":")
    if len(parts) not in (2, 3):
        _fail("--frames takes a:b or a:b:step (frame indices, b exclusive), not '%s'" % text)
    try:
        values = [int(v) if v.strip() else None for v in parts]
    except ValueError:
        _fail("--frames takes integers: a:b or a:b:step, not '%s'" % text)
    if len(values) == 3 and values[2] == 0:
        _fail("--frames: the step cannot be 0")
    return slice(*values)


class Frames:
    """The frames that render/voxelize read: FILE [TRAJECTORY] with --frames, --time or neither.

    for index, time, poly in frames: ...   (index = frame index, time = None without time steps)
    An empty or out-of-range step is an error that lists the file's times; with neither option a
    file whose first frames are empty (a LAMMPS pour) gives its first non-empty frame and says so.
    """

    def __init__(self, args):
        import vtk
        self.label = args.file + (" + " + args.trajectory if args.trajectory else "")
        self.reader = reader_for(args.file, args.trajectory)
        self.errors = _Errors(self.reader)
        self.reader.UpdateInformation()
        self._check_errors()
        info = self.reader.GetOutputInformation(0)
        key = vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS()
        self.times = list(info.Get(key)) if info.Has(key) else []
        count = max(1, len(self.times))
        if args.frames is not None and args.time is not None:
            _fail("give --frames or --time, not both")
        self.first_non_empty = args.frames is None and args.time is None
        if args.frames is not None:
            self.indices = list(range(count))[_parse_frames(args.frames)]
            if not self.indices:
                _fail("--frames %s selects none of the %d frame(s) of %s (times: %s)"
                      % (args.frames, count, self.label, _times_text(self.times) or "none"))
        elif args.time is not None:
            if not self.times:
                _fail("%s has one frame and no time steps; --time is for files with several "
                      "frames" % self.label)
            t = args.time + 1e-6 * max(1.0, abs(args.time))  # times are often float32 in files
            if t < self.times[0] or args.time > self.times[-1] + 1e-6 * max(1.0, abs(self.times[-1])):
                _fail("--time %g is outside the times of %s: %s"
                      % (args.time, self.label, _times_text(self.times)))
            self.indices = [max(i for i, ti in enumerate(self.times) if ti <= t)]
        else:
            self.indices = [0]

    def _check_errors(self):
        if self.errors.messages:
            _fail(self.errors.messages[0])

    def time_of(self, index):
        return self.times[index] if self.times else None

    def read(self, index):
        t = self.time_of(index)
        if t is None:
            self.reader.Update()
        else:
            self.reader.UpdateTimeStep(t)
        self._check_errors()
        return self.reader.GetOutput()

    def describe(self, index):
        t = self.time_of(index)
        return "frame %d" % index + ("" if t is None else " (t = %g)" % t)

    def __len__(self):
        return len(self.indices)

    def __iter__(self):
        for index in self.indices:
            poly = self.read(index)
            if poly.GetNumberOfPoints() == 0 and self.first_non_empty:
                later = index + 1
                while later < max(1, len(self.times)):
                    poly = self.read(later)
                    if poly.GetNumberOfPoints() > 0:
                        break
                    later += 1
                if poly.GetNumberOfPoints() == 0:
                    _fail("no frame of %s has particles (times: %s)"
                          % (self.label, _times_text(self.times) or "none"))
                print("%s: %s has no particles; using %s, the first that has (--time or --frames "
                      "pick another)" % (self.label, self.describe(index), self.describe(later)),
                      file=sys.stderr)
                index = later
            elif poly.GetNumberOfPoints() == 0:
                _fail("%s of %s has no particles; its times: %s"
                      % (self.describe(index), self.label, _times_text(self.times) or "none"))
            yield index, self.time_of(index), poly


def _output_name(pattern, index, many):
    """-o with the frame index filled in (out_%04d.png); a plain name for a single frame."""
    if "%" in pattern:
        try:
            return pattern % index
        except (TypeError, ValueError):
            _fail("-o '%s': the pattern takes one integer, the frame index (e.g. out_%%04d.png)" % pattern)
    if many:
        _fail("several frames need a pattern in -o for the frame index, e.g. out_%%04d.png (got '%s')"
              % pattern)
    return pattern


def _frame_progress(done, total):
    """A progress bar over the frames on stderr (a terminal only: logs get the numbered lines)."""
    if total > 1 and sys.stderr.isatty():
        sys.stderr.write("\r%-12s [%-30s] %d/%d" % ("frames", "#" * int(30 * done / total), done, total))
        sys.stderr.write("\n" if done == total else "")
        sys.stderr.flush()


def _frame_line(done, total, text):
    """One line per frame on stdout, "[k/n] " first when there are several; clears the bar."""
    if total > 1 and sys.stderr.isatty():
        sys.stderr.write("\r" + " " * 60 + "\r")
        sys.stderr.flush()
    print(("[%d/%d] " % (done, total) if total > 1 else "") + text)
    sys.stdout.flush()


def voxelizer(args, reader):
    import particleao
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputConnection(reader.GetOutputPort())
    vox.SetResolution(args.resolution)
    getattr(vox, "SetMethodTo" + {"auto": "Auto", "gather": "Gather", "scatter": "Scatter",
                                   "scatter-sorted": "ScatterSorted"}[args.method])()
    getattr(vox, "SetBackendTo" + {"auto": "Auto", "gpu": "GPU", "cpu": "CPU"}[args.backend])()
    if args.samples:
        vox.SetCoverageToSampled()
        vox.SetSamplesPerAxis(args.samples)
    return vox


def cmd_voxelize(args):
    import particleao
    out = args.output
    kind = os.path.splitext(out)[1].lower()
    if kind not in (".vdb", ".vti"):
        _fail("the output must end in .vdb (OpenVDB, all pyramid levels) or .vti (VTK image, "
              "level 0): got '%s'" % out)
    if kind == ".vdb" and not hasattr(particleao, "vtkParticleVDBWriter"):
        _fail("this build has no OpenVDB support (install libopenvdb-dev and rebuild); "
              "write a .vti instead")
    frames = Frames(args)
    many = len(frames) > 1
    _output_name(args.output, 0, many)  # a bad pattern fails before any work
    vox = voxelizer(args, frames.reader)
    errors = _Errors(vox)
    if not many:
        vox.AddObserver("ProgressEvent", _progress("voxelizing"))
    writer = None
    for done, (index, t, poly) in enumerate(frames, 1):
        out = _output_name(args.output, index, many)
        start = time.perf_counter()
        if t is None:
            vox.Update()
        else:
            vox.UpdateTimeStep(t)
        if errors.messages:
            _fail(errors.messages[0])
        if writer is None:
            writer = _voxel_writer(kind, vox)
        _frame_line(done, len(frames), _write_voxels(
            writer, vox, out, start, "%s%s" % (frames.label, "" if t is None else " t=%g" % t), poly))
        _frame_progress(done, len(frames))


def _voxel_writer(kind, vox):
    import vtk
    import particleao
    if kind == ".vdb":
        writer = particleao.vtkParticleVDBWriter()
        writer.SetInputConnection(vox.GetOutputPort(1))
    else:
        writer = vtk.vtkXMLImageDataWriter()
        writer.SetInputConnection(vox.GetOutputPort(0))
        # Inline binary, not the default appended section: Debian 12's ParaView 5.11 VTK cannot
        # read appended .vti files back ("junk after document element", its XML parser with
        # expat 2.5), not even ones it wrote itself.
        writer.SetDataModeToBinary()
    writer.errors = _Errors(writer)
    return writer


def _write_voxels(writer, vox, out, start, label, poly):
    writer.SetFileName(out)
    if not writer.Write() or writer.errors.messages:
        _fail(writer.errors.messages[0] if writer.errors.messages else "could not write '%s'" % out)
    image = vox.GetOutput()
    fd = image.GetFieldData()
    return ("%s: %d particles -> %s grid %s, voxel %.4g, %s on %s, %.0f ms; wrote %s (%.1f KiB)"
          % (label, poly.GetNumberOfPoints(),
             fd.GetAbstractArray("coverage_used").GetValue(0), "x".join(map(str, image.GetDimensions())),
             image.GetSpacing()[0], fd.GetAbstractArray("method_used").GetValue(0),
             fd.GetAbstractArray("backend_used").GetValue(0), 1000 * (time.perf_counter() - start),
             out, os.path.getsize(out) / 1024))


def cmd_render(args):
    if not os.environ.get("DISPLAY"):
        _fail("render needs an X display (this VTK renders through GLX): run it as "
              "'xvfb-run -a -s \"-screen 0 1280x1024x24\" python3 -m particleao render ...' "
              "(package xvfb), or from a desktop session")
    if not args.output.lower().endswith(".png"):
        _fail("the output must be a .png file, not '%s'" % args.output)
    folder = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(folder):
        _fail("the folder of '%s' does not exist" % args.output)
    frames = Frames(args)
    many = len(frames) > 1
    _output_name(args.output, 0, many)  # a bad pattern fails before any work
    window = None
    for done, (index, t, poly) in enumerate(frames, 1):
        if window is None:
            window, mapper, errors = _render_setup(args, frames, poly)
        out = _output_name(args.output, index, many)
        start = time.time()
        _render_frame(args, window, mapper, errors, out)
        _frame_line(done, len(frames), "%s%s: %d particles, AO %s (R = %.3g), %dx%d in %.1f s -> %s"
                    % (frames.label, "" if t is None else " t=%g" % t, poly.GetNumberOfPoints(),
                       mapper.GetAOModeAsString(), mapper.GetAORadiusUsed(), args.size, args.size,
                       time.time() - start, out))
        _frame_progress(done, len(frames))


def _render_setup(args, frames, poly):
    """Window, renderer and mapper for the first frame (the camera stays for the next ones)."""
    import vtk
    import particleao
    reader = frames.reader
    mapper = particleao.vtkParticleAOMapper()
    errors = _Errors(mapper)
    mapper.SetInputConnection(reader.GetOutputPort())
    getattr(mapper, "SetAOModeTo" + {"none": "None", "cone": "ConeTraced", "ray": "RayCast"}[args.ao])()
    mapper.SetAORadius(args.ao_radius)
    mapper.SetNumberOfCones(args.cones)
    mapper.SetVoxelResolution(args.resolution)
    mapper.SetTotalRays(args.rays)
    mapper.SetRaysPerFrame(min(8, args.rays))
    mapper.SetAOOnly(args.ao_only)
    if args.color_by:
        array = poly.GetPointData().GetArray(args.color_by)
        if array is None:
            names = [poly.GetPointData().GetArrayName(i) for i in range(poly.GetPointData().GetNumberOfArrays())]
            _fail("no point array '%s' in '%s'; it has: %s" % (args.color_by, frames.label, ", ".join(n for n in names if n)))
        lut = vtk.vtkLookupTable()
        lut.SetHueRange(0.667, 0.0)
        lut.SetTableRange(array.GetRange())
        mapper.SetLookupTable(lut)
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(args.color_by)
        mapper.UseLookupTableScalarRangeOn()
        mapper.ScalarVisibilityOn()
    else:
        mapper.ScalarVisibilityOff()
    view = particleao.OffscreenView(mapper, (args.size, args.size), background=(1, 1, 1))
    view.actor.GetProperty().SetColor(0.9, 0.9, 0.85)
    view.turn(args.azimuth, args.elevation, zoom=1.3)
    return view.window, mapper, errors


def _render_frame(args, window, mapper, errors, out):
    import vtk
    window.Render()
    if args.ao == "ray":
        while not mapper.IsConverged():
            window.Render()
            done = mapper.GetNumberOfAccumulatedRays() / float(args.rays)
            sys.stderr.write("\r%-12s [%-30s] %3d%%" % ("ray casting", "#" * int(30 * done), 100 * done))
            sys.stderr.flush()
        sys.stderr.write("\n")
    if errors.messages:
        _fail(errors.messages[0])
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def cmd_bench(args):
    import statistics
    reader = read(args.file, args.time)
    n = reader.GetOutput().GetNumberOfPoints()
    stages = ("hash", "scan", "sort", "voxelize", "pyramid", "readback", "total")
    print("%s: %d particles, resolution %d, %s coverage; median of %d runs, ms; max error: largest "
          "|density - CPU reference| over the voxels\n"
          % (args.file, n, args.resolution, "Sampled(%d)" % args.samples if args.samples else "Exact",
             args.runs))
    print("| backend/method | " + " | ".join(stages) + " | max error |")
    print("|---" * (len(stages) + 2) + "|")
    from vtkmodules.util.numpy_support import vtk_to_numpy
    args.backend, args.method = "cpu", "gather"
    reference = voxelizer(args, reader)
    reference.Update()  # the CPU reference every row is compared with
    ref = vtk_to_numpy(reference.GetOutput().GetPointData().GetArray("density")).astype(float)
    for backend, method in (("gpu", "gather"), ("gpu", "scatter"), ("gpu", "scatter-sorted"),
                            ("gpu", "auto"), ("cpu", "gather")):
        args.backend, args.method = backend, method
        vox = voxelizer(args, reader)
        errors = _Errors(vox)
        vox.Update()  # warm-up: shader compilation
        samples = []
        for _ in range(args.runs):
            vox.Modified()
            vox.Update()
            fd = vox.GetOutput().GetFieldData()
            samples.append([fd.GetArray("time_%s_ms" % s).GetValue(0) for s in stages])
        if errors.messages:
            _fail(errors.messages[0])
        fd = vox.GetOutput().GetFieldData()
        label = "%s/%s" % (fd.GetAbstractArray("backend_used").GetValue(0),
                           fd.GetAbstractArray("method_used").GetValue(0))
        med = [statistics.median(s[i] for s in samples) for i in range(len(stages))]
        d = vtk_to_numpy(vox.GetOutput().GetPointData().GetArray("density")).astype(float)
        error = float(abs(d - ref).max()) if d.shape == ref.shape else float("nan")
        print("| %s | %s | %.1e |" % (label, " | ".join("%.1f" % m for m in med), error))


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m particleao",
        description="ParticleAO: particle files rendered with ambient occlusion, and their voxel "
                    "density, on the GPU (OpenGL; Mesa's llvmpipe on machines without a GPU).",
        epilog="Examples: python3 -m particleao render Data/il2.pdb -o il2.png --ao cone; "
               "python3 -m particleao voxelize Data/il2.pdb -o il2.vdb --resolution 128")
    sub = parser.add_subparsers(dest="command", metavar="command")
    sub.required = True

    def common(p):
        p.add_argument("file", help="particle file (.pdb .pqr .gro .xyz .lammpstrj, LAMMPS data)")
        p.add_argument("--resolution", type=int, default=128, metavar="N",
                       help="voxels along the longest edge (default 128)")
        p.add_argument("--method", choices=("auto", "gather", "scatter", "scatter-sorted"),
                       default="auto", help="how voxels are filled on the GPU (default auto)")
        p.add_argument("--backend", choices=("auto", "gpu", "cpu"), default="auto",
                       help="auto: the GPU where it is faster (not on a GL that runs on the CPU, e.g. llvmpipe) (default)")
        p.add_argument("--samples", type=int, default=0, metavar="K",
                       help="Sampled coverage with K^3 sub-samples (default: Exact)")
        p.add_argument("--time", type=float, default=None, metavar="T",
                       help="time step of a multi-frame file (default: the first with particles)")

    def frames_options(p):
        p.add_argument("trajectory", nargs="?", default=None,
                       help="trajectory of FILE (XTC, TRR, DCD, NetCDF, ...: read through MDAnalysis)")
        p.add_argument("--frames", default=None, metavar="a:b[:step]",
                       help="frame indices as a Python slice (b exclusive): one output per frame, "
                            "-o with %%d for the index (out_%%04d.png)")

    p = sub.add_parser("render", help="render a particle file with ambient occlusion to a PNG",
                       description="Render the particles of a file as spheres with ambient "
                                   "occlusion (needs an X display: xvfb-run -a on a server).",
                       epilog="Example: python3 -m particleao render Data/1tii.pdb -o 1tii.png "
                              "--ao cone --color-by bfactor")
    common(p)
    frames_options(p)
    p.add_argument("-o", "--output", required=True, help="OUT.png, or out_%%04d.png for several frames")
    p.add_argument("--ao", choices=("cone", "ray", "none"), default="cone",
                   help="cone: voxel cone tracing (fast); ray: ray casting until --rays per pixel "
                        "(the ground truth); none: no occlusion (default cone)")
    p.add_argument("--ao-radius", type=float, default=0.0, metavar="R",
                   help="only spheres within R occlude (default: 4 x the largest radius)")
    p.add_argument("--cones", type=int, default=9, help="cones per pixel for --ao cone (1-32, default 9, the mapper's)")
    p.add_argument("--rays", type=int, default=256, help="rays per pixel for --ao ray (default 256)")
    p.add_argument("--ao-only", action="store_true", help="draw the accessibility as grey, no colours")
    p.add_argument("--color-by", default=None, metavar="ARRAY",
                   help="colour by a point array of the file (e.g. bfactor, element, type)")
    p.add_argument("--size", type=int, default=800, help="image width and height in pixels (default 800)")
    p.add_argument("--azimuth", type=float, default=0.0, help="camera turn about the view up, degrees")
    p.add_argument("--elevation", type=float, default=0.0, help="camera tilt, degrees")
    p.set_defaults(run=cmd_render)
    p = sub.add_parser("voxelize", help="write the voxel density of a particle file",
                       description="Voxelize a particle file: .vdb gets every pyramid level as "
                                   "sparse OpenVDB grids, .vti the finest level.")
    common(p)
    frames_options(p)
    p.add_argument("-o", "--output", required=True,
                   help="OUT.vdb or OUT.vti, or out_%%04d.vdb for several frames")
    p.set_defaults(run=cmd_voxelize)
    p = sub.add_parser("bench", help="time every method on a particle file, with its error",
                       description="Per-stage times of Gather, Scatter, ScatterSorted, Auto (GPU) "
                                   "and the CPU reference, and each one's largest difference to "
                                   "the CPU reference, as a markdown table.")
    common(p)
    p.add_argument("--runs", type=int, default=3, help="timed runs per method (median)")
    p.set_defaults(run=cmd_bench)
    args = parser.parse_args(argv)
    if args.resolution < 1:
        _fail("--resolution must be at least 1")
    if args.samples < 0 or args.samples > 16:
        _fail("--samples must be between 1 and 16 (or 0 for Exact)")
    if args.command == "render":
        if not 1 <= args.cones <= 32:
            _fail("--cones must be between 1 and 32")
        if args.rays < 1:
            _fail("--rays must be at least 1")
        if not 16 <= args.size <= 8192:
            _fail("--size must be between 16 and 8192 pixels")
        if args.ao_radius < 0:
            _fail("--ao-radius must be positive (or 0 for automatic)")
    args.run(args)


if __name__ == "__main__":
    main()
