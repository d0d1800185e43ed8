"""Ambient occlusion: frame time against AO error, vtkParticleAOMapper (ConeTraced) against VTK's
vtkOpenGLSphereMapper + vtkSSAOPass, both against converged RayCast and against the independent
Embree reference (Testing/Reference), on one turned view of real data.

    PYTHONPATH=build/lib/python3/dist-packages Utilities/with-xvfb.sh /usr/bin/python3 \\
        Testing/Benchmarks/BenchmarkAO.py [--size 1024] [--ref-rays 1024] [--runs 5] \\
        [--data Data/1tii.pdb] [--view 35,25,20] [--near 32/2.5,0/0] [--pyramids 0,1] \\
        [--reference build/bin/ParticleAOReferenceAO] \\
        [--plots Testing/Benchmarks]

The view is VTK's default camera turned by --view = azimuth, elevation, roll (degrees): not the
default view, which hides errors that depend on the camera's frame. The Embree reference traces
32 x 32 stratified rays per pixel for the same camera ("ref" columns: its own error is well
below RayCast's).

Every configuration renders the same view at size x size. A is read as float per pixel
(vtkParticleAOMapper.GetAOImage) for our modes; SSAO's A is its output on white spheres lit by
ambient light only (colour = A), read back as 8-bit. Errors are over the pixels the particles
cover, against RayCast with --ref-rays rays per pixel; "RMSE*" removes the reference's own Monte
Carlo variance (mean of A(1-A)/rays). Frame times are medians of --runs renders, each ending
with a pixel read so that the GPU work is included; the GPU scene is not rebuilt. RayCast and
SSAO compute every frame afresh (the mapper or the pass marked modified). For ConeTraced, whose
surface cache (SetSurfaceCacheResolution) keeps A across frames: "cold frame ms" is the frame
after a data or setting change (the mapper marked modified; a still render then takes the sparse
estimate), "first turn ms" the next frame, the camera turned (it fills the cache), and "frame ms"
the median of the frames after it, the camera turning by --turn degrees of azimuth (and half of
it in elevation) per frame, as while a user turns the view (still renders: every pixel's A
complete). The errors are of the first view's A, the cache filled. Pass times come from the
mapper's MeasureTimes (of the turning frames).
"""
import argparse
import itertools
import math
import os
import statistics
import sys
import time

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import particleao

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(HERE, "..", "Reference"))
sys.path.insert(0, HERE)
from benchlib.scenes import ReadPolyData  # noqa: E402  (through the project's readers)
from benchlib.ssao import ambient_white, ssao_pass, white_spheres  # noqa: E402
from reference_ao import camera_of, reference_image  # noqa: E402


class Scene:
    def __init__(self, poly, size, mapper, view=(0.0, 0.0, 0.0)):
        self.mapper = mapper
        mapper.SetInputData(poly)
        shown = particleao.OffscreenView(mapper, (size, size), background=(0, 0, 0))
        self.actor, self.renderer, self.window = shown.actor, shown.renderer, shown.window
        shown.turn(*view, zoom=1.4)
        self.renderer.ResetCameraClippingRange()
        self.size = size

    def sync(self):
        pixels = vtk.vtkUnsignedCharArray()
        self.window.GetPixelData(0, 0, 0, 0, 0, pixels, 0)

    def timed_render(self, before=None):
        if before:
            before()
        t = time.perf_counter()
        self.window.Render()
        self.sync()
        return 1000.0 * (time.perf_counter() - t)

    def turning_renders(self, step, frames):
        """Times `frames` renders of a camera turning by `step` degrees of azimuth and half of it
        in elevation per frame (as a user turning the view), then puts the camera back where it
        was and renders once more, untimed (the A of that view is what the errors compare).
        Returns the times and the mapper's pass times of each."""
        camera = self.renderer.GetActiveCamera()
        start = vtk.vtkCamera()
        start.DeepCopy(camera)
        times, passes = [], []
        for _ in range(frames):
            camera.Azimuth(step)
            camera.Elevation(0.5 * step)
            camera.OrthogonalizeViewUp()
            self.renderer.ResetCameraClippingRange()
            times.append(self.timed_render())
            passes.append(self.pass_times())
        camera.DeepCopy(start)
        self.window.Render()
        return times, passes

    def pass_times(self):
        m = self.mapper
        return (m.GetGBufferTime(), m.GetAOTime(), m.GetShadeTime())

    def grey(self):
        """The window's red channel in [0, 1], bottom row first."""
        pixels = vtk.vtkUnsignedCharArray()
        s = self.size - 1
        self.window.GetPixelData(0, 0, s, s, 0, pixels, 0)
        return vtk_to_numpy(pixels).reshape(self.size, self.size, 3)[..., 0] / 255.0

    def png(self, path):
        f = vtk.vtkWindowToImageFilter()
        f.SetInput(self.window)
        f.ReadFrontBufferOff()
        f.Update()
        w = vtk.vtkPNGWriter()
        w.SetFileName(path)
        w.SetInputConnection(f.GetOutputPort())
        w.Write()


def ao_image(mapper, size):
    a = vtk.vtkFloatArray()
    s = [0, 0]
    mapper.GetAOImage(a, s)
    return vtk_to_numpy(a).reshape(s[1], s[0]).copy()


def errors(A, ref, mask, rays, exact):
    """RMSE, RMSE less the RayCast reference's variance, max error (against RayCast); RMSE and
    mean error against the Embree reference `exact`."""
    d = A[mask] - ref[mask]
    rmse = math.sqrt(float(np.mean(d * d)))
    var = float(np.mean(ref[mask] * (1 - ref[mask]))) / rays
    both = mask & np.isfinite(exact)
    e = A[both] - exact[both]
    return (rmse, math.sqrt(max(rmse * rmse - var, 0.0)), float(np.max(np.abs(d))),
            math.sqrt(float(np.mean(e * e))), float(np.mean(e)))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--data", default=os.path.join(HERE, "..", "..", "Data", "1tii.pdb"))
    p.add_argument("--size", type=int, default=1024)
    p.add_argument("--ref-rays", type=int, default=1024)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--cones", default="3,6,9,16")
    p.add_argument("--apertures", default="0,45,90", help="degrees, 0 = automatic")
    p.add_argument("--near", default="32/2.5,0/0",
                   help="near fields, rays/length in largest radii (0/0 = none; the first is pictured)")
    p.add_argument("--ray-counts", default="1,4,16,64",
                   help="RayCast rays per pixel to time against the reference (one render each)")
    p.add_argument("--pyramids", default="2",
                   help="ConePyramid values (0 = MeanDensity; 1 = DirectionalOpacity; 2 = Automatic, "
                        "the default; each rebuilds the scene before its rows)")
    p.add_argument("--sparse", default="1",
                   help="SparseEstimate values to time (1 = on, the default; 0 = every pixel estimates)")
    p.add_argument("--plots", default=None, help="folder for the plot and the pictures")
    p.add_argument("--view", default="35,25,20", help="azimuth,elevation,roll from VTK's default view")
    p.add_argument("--turn", type=float, default=5.0,
                   help="ConeTraced's frames: degrees of azimuth the camera turns per frame")
    p.add_argument("--reference", default=os.environ.get(
                       "PARTICLEAO_REFERENCE_AO", os.path.join(HERE, "..", "..", "build", "bin", "ParticleAOReferenceAO")),
                   help="the Embree reference executable (default: $PARTICLEAO_REFERENCE_AO, else build/bin/)")
    args = p.parse_args()
    if not os.access(args.reference, os.X_OK):
        sys.exit(f"BenchmarkAO: no Embree reference at {args.reference}: build the project "
                 "(Utilities/setup.sh) or give --reference")
    poly = ReadPolyData(args.data)
    size = args.size
    view = tuple(float(v) for v in args.view.split(","))

    ours = Scene(poly, size, particleao.vtkParticleAOMapper(), view)
    m = ours.mapper
    m.SetAOOnly(True)
    m.SetMeasureTimes(True)
    ours.window.Render()
    renderer = [l for l in ours.window.ReportCapabilities().splitlines() if "renderer string" in l.lower()]
    print(f"# {os.path.basename(args.data)}: {poly.GetNumberOfPoints()} particles, {size}x{size}; "
          f"{renderer[0].strip() if renderer else 'unknown renderer'}")

    # Reference: converged RayCast.
    m.SetAOModeToRayCast()
    m.SetRaysPerFrame(8)
    m.SetTotalRays(args.ref_rays)
    t = time.perf_counter()
    ours.window.Render()
    frames = 1
    while not m.IsConverged():
        ours.window.Render()
        frames += 1
    ref_s = time.perf_counter() - t
    ref = ao_image(m, size)
    mask = np.isfinite(ref)
    R = m.GetAORadiusUsed()
    print(f"# reference: RayCast {args.ref_rays} rays/pixel in {frames} frames, {ref_s:.1f} s; "
          f"R = {R:.2f}; {int(mask.sum())} covered pixels")
    spheres = np.column_stack([vtk_to_numpy(poly.GetPoints().GetData()),
                               vtk_to_numpy(poly.GetPointData().GetArray("radius"))])
    t = time.perf_counter()
    exact = reference_image(args.reference, spheres, camera_of(ours.renderer.GetActiveCamera()),
                            (size, size), R, 32)[0].astype(np.float64)
    print(f"# Embree reference: 32x32 stratified rays/pixel, {time.perf_counter() - t:.1f} s; mean A "
          f"{np.nanmean(exact):.4f} (RayCast {args.ref_rays}: {np.nanmean(ref):.4f}); view "
          f"azimuth/elevation/roll {args.view}")
    ray_frame = statistics.median(ours.timed_render(m.Modified) for _ in range(max(1, args.runs // 2)))
    if args.plots:
        ours.window.Render()
        while not m.IsConverged():
            ours.window.Render()
        ours.png(os.path.join(args.plots, "ao-raycast.png"))

    rows = []
    # No AO at all: the impostors alone.
    m.SetAOModeToNone()
    none_ms = statistics.median(ours.timed_render() for _ in range(args.runs))
    rows.append(("vtkParticleAOMapper None", none_ms, None, None, None, None, "-"))
    rows.append((f"RayCast, {m.GetRaysPerFrame()} rays/frame", ray_frame, None, None, None, None, "-"))
    e = errors(ref, ref, mask, args.ref_rays, exact)
    rows.append((f"RayCast {args.ref_rays} rays (converged)", ref_s * 1000.0, None, None, None, None, "-",
                 e[3], e[4]))
    # RayCast with few rays: one render of N rays per pixel (ConvergeInOneRender), timed.
    m.SetAOModeToRayCast()
    m.SetConvergeInOneRender(True)
    for rays in [int(r) for r in args.ray_counts.split(",") if r]:
        m.SetTotalRays(rays)
        m.SetRaysPerFrame(min(rays, 8))
        times = [ours.timed_render(m.Modified) for _ in range(max(1, args.runs // 2))]
        A = ao_image(m, size)
        rmse, rmse_c, worst, ex_rmse, ex_mean = errors(A, ref, mask, args.ref_rays, exact)
        rows.append((f"RayCast {rays} rays", statistics.median(times), None, rmse, rmse_c, worst, f"ray {rays}",
                     ex_rmse, ex_mean))
    m.SetConvergeInOneRender(False)
    m.SetRaysPerFrame(8)

    # ConeTraced configurations; the picture is of the default cone count (else the last row).
    default_cones = particleao.vtkParticleAOMapper().GetNumberOfCones()
    default_pyramid = particleao.vtkParticleAOMapper().GetConePyramid()
    pictured = None
    m.SetAOModeToConeTraced()
    ours.window.Render()
    builds = {m.GetConePyramid(): m.GetSceneBuildTime()}  # per ConePyramid: its first scene build
    nears = [tuple(float(v) for v in n.split("/")) for n in args.near.split(",")]
    sparses = [bool(int(v)) for v in args.sparse.split(",")]
    pyramids = [int(v) for v in args.pyramids.split(",")]
    for pyramid, (near_rays, near_length), cones, sparse in itertools.product(
            pyramids, nears, [int(c) for c in args.cones.split(",")], sparses):
        m.SetConePyramid(pyramid)
        m.SetNearFieldRays(int(near_rays))
        m.SetNearFieldLength(near_length)
        m.SetSparseEstimate(sparse)
        near = f", near {int(near_rays)} rays {near_length:g} r" if near_rays > 0 else ", no near field"
        near += "" if sparse else ", every pixel"
        for aperture in [float(a) for a in args.apertures.split(",")]:
            m.SetNumberOfCones(cones)
            m.SetConeAperture(aperture)
            ours.window.Render()  # a new aperture may need other pyramid levels: build them first
            used = ["mean density", "directional opacity"][m.GetConePyramidUsed()]
            kind = f", automatic: {used}" if pyramid == 2 else f", {used}"
            if pyramid not in builds:
                builds[pyramid] = m.GetSceneBuildTime()
            # Cold: the frame after a data or setting change (the mapper marked modified: its
            # surface cache cleared); then the frames of a turning camera (the cache kept).
            cold = [ours.timed_render(m.Modified) for _ in range(args.runs)]
            times, passes = ours.turning_renders(args.turn, args.runs + 1)
            first_turn, times, passes = times[0], times[1:], passes[1:]
            A = ao_image(m, size)
            rmse, rmse_c, worst, ex_rmse, ex_mean = errors(A, ref, mask, args.ref_rays, exact)
            split = [statistics.median(p[i] for p in passes) for i in range(3)]
            label = (f"ConeTraced {cones} cones, aperture {'auto' if aperture == 0 else f'{aperture:g} deg'}"
                     + near + kind)
            key = (f"{cones}/{aperture:g}" + (f" n{int(near_rays)}/{near_length:g}" if near_rays > 0 else " n0")
                   + ({0: " mean", 1: " dir", 2: ""}[pyramid]))
            rows.append((label, statistics.median(times), split, rmse, rmse_c, worst, key + ("" if sparse else " e"),
                         ex_rmse, ex_mean, statistics.median(cold), first_turn))
            if (args.plots and cones == default_cones and aperture == 0 and sparse and pyramid == default_pyramid
                    and pictured is None):
                ours.window.Render()
                ours.png(os.path.join(args.plots, "ao-conetraced.png"))
                pictured = label
    if args.plots and pictured is None:
        ours.window.Render()
        ours.png(os.path.join(args.plots, "ao-conetraced.png"))
        pictured = rows[-1][0]
    if args.plots:
        m.SetAOModeToNone()
        m.SetAOOnly(False)
        ours.window.Render()
        ours.png(os.path.join(args.plots, "ao-none.png"))

    # VTK: vtkOpenGLSphereMapper + vtkSSAOPass, white spheres in ambient light only.
    sphere = white_spheres(poly)
    vtk_scene = Scene(sphere.GetInput(), size, sphere, view)
    ambient_white(vtk_scene.actor, vtk_scene.renderer)
    vtk_scene.renderer.SetActiveCamera(ours.renderer.GetActiveCamera())
    plain_ms = statistics.median(vtk_scene.timed_render() for _ in range(args.runs))
    rows.append(("vtkOpenGLSphereMapper, no AO", plain_ms, None, None, None, None, "-"))
    for kernel in (32, 128):
        ssao = ssao_pass(R, kernel)
        vtk_scene.renderer.SetPass(ssao)
        vtk_scene.window.Render()
        times = [vtk_scene.timed_render(ssao.Modified) for _ in range(args.runs)]
        A = vtk_scene.grey()
        rmse, rmse_c, worst, ex_rmse, ex_mean = errors(A, ref, mask, args.ref_rays, exact)
        rows.append((f"vtkSSAOPass kernel {kernel}", statistics.median(times), None, rmse, rmse_c, worst, f"ssao{kernel}",
                     ex_rmse, ex_mean))
        if args.plots and kernel == 128:
            vtk_scene.png(os.path.join(args.plots, "ao-ssao.png"))

    print()
    print(f"ConeTraced: frame ms with the camera turning {args.turn:g} deg per frame; cold: after a data "
          "or setting change; first turn: the frame after it (the surface cache filled)")
    print()
    print("| configuration | frame ms | cold frame ms | first turn ms | G-buffer / AO / shade ms | RMSE | RMSE* | "
          "max error | RMSE ref | mean err ref |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for label, ms, split, rmse, rmse_c, worst, *ex in rows:
        s = " / ".join(f"{x:.0f}" for x in split) if split else "-"
        e = (f"{rmse:.4f} | {rmse_c:.4f} | {worst:.3f}") if rmse is not None else "- | - | -"
        x = f"{ex[1]:.4f} | {ex[2]:+.4f}" if len(ex) >= 3 else "- | -"
        cold = f"{ex[3]:.0f} | {ex[4]:.0f}" if len(ex) >= 5 else "- | -"
        print(f"| {label} | {ms:.0f} | {cold} | {s} | {e} | {x} |")
    print("\nConeTraced scene build (hash grid + pyramid, once per data change): " + ", ".join(
        f"{['mean density', 'directional opacity', 'automatic'][k]} {v:.0f} ms" for k, v in sorted(builds.items())))
    ssao128 = [r for r in rows if r[0] == "vtkSSAOPass kernel 128"][0]
    ssao32 = [r for r in rows if r[0] == "vtkSSAOPass kernel 32"][0]
    cones = [r for r in rows if r[0].startswith("ConeTraced")]
    dm = particleao.vtkParticleAOMapper()
    n = dm.GetNumberOfCones()
    default_key = f"{n}/0 n{dm.GetNearFieldRays()}/{dm.GetNearFieldLength():g}"
    default = [r for r in cones if r[6] == default_key]
    if default:
        d = default[0]
        print(f"Target (defaults, {n} cones): frame of a turning camera / SSAO-32 frame = {d[1] / ssao32[1]:.2f} "
              f"(<= 1.5), / SSAO-128 = {d[1] / ssao128[1]:.2f}; cold frame / SSAO-32 = {d[9] / ssao32[1]:.2f}, "
              f"first turn {d[10] / ssao32[1]:.2f}; "
              f"RMSE {d[3]:.4f} vs SSAO-32 {ssao32[3]:.4f}, SSAO-128 {ssao128[3]:.4f}")
    better = [r for r in cones if r[3] < min(ssao32[3], ssao128[3])]
    if better:
        f = min(better, key=lambda r: r[1])
        print(f"Fastest ConeTraced with a lower RMSE than SSAO: {f[0]}: {f[1]:.0f} ms = "
              f"{f[1] / ssao32[1]:.2f} x SSAO-32, {f[1] / ssao128[1]:.2f} x SSAO-128, RMSE {f[3]:.4f}")

    if args.plots:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4.5))
        for label, ms, _, rmse, _, _, key, *_ in rows:
            if rmse is None:
                continue
            colour = ("tab:red" if key.startswith("ssao") else "tab:green" if key.startswith("ray")
                      else "tab:blue")
            ax.scatter(ms, rmse, color=colour)
            ax.annotate(key if not key.startswith("ssao") else label.replace("vtkSSAOPass ", "SSAO "),
                        (ms, rmse), fontsize=7, xytext=(3, 3), textcoords="offset points")
        gl = renderer[0].split(":", 1)[-1].split("(")[0].strip() if renderer else "GL"
        ax.set_xlabel(f"frame time, ms ({size}x{size}, {gl}; ConeTraced: camera turning {args.turn:g} deg/frame)")
        ax.set_ylabel("AO RMSE vs converged RayCast")
        ax.set_title("Blue: ConeTraced (cones/aperture deg, n near rays/length r; e: every pixel);\n"
                     "green: RayCast (rays); red: vtkSSAOPass", fontsize=9)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(args.plots, "ao-time-vs-error.png"), dpi=110)
        # Pictures side by side: no AO, ConeTraced, RayCast, SSAO.
        names = ["ao-none.png", "ao-conetraced.png", "ao-raycast.png", "ao-ssao.png"]
        reader = vtk.vtkPNGReader()
        tiles = []
        for n in names:
            reader.SetFileName(os.path.join(args.plots, n))
            reader.Update()
            img = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
            dims = reader.GetOutput().GetDimensions()
            tiles.append(img.reshape(dims[1], dims[0], -1)[::-1, :, :3])
        fig, axes = plt.subplots(1, 4, figsize=(16, 4.4))
        for ax, tile, title in zip(axes, tiles, ["no AO (shaded)", pictured.replace(", aperture auto", "") + " (A)", f"RayCast {args.ref_rays} rays (A)", "vtkSSAOPass kernel 128 (A)"]):
            ax.imshow(tile)
            ax.set_title(title)
            ax.axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(args.plots, "ao-side-by-side.png"), dpi=80)
        for n in names:
            os.remove(os.path.join(args.plots, n))
        print(f"plot: {os.path.join(args.plots, 'ao-time-vs-error.png')}, pictures: "
              f"{os.path.join(args.plots, 'ao-side-by-side.png')}")


if __name__ == "__main__":
    main()
