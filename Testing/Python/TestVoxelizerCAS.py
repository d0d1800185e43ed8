"""The GPU voxelizer's compare-and-swap scatter: the path taken where GL_NV_shader_atomic_float is
absent (forced here with PARTICLEAO_NO_ATOMIC_FLOAT=1, as on such a GPU). For Scatter,
ScatterSorted and the split Gather (it scatters the large particles), on real data:
- the CAS path was taken: field data "atomics_used" is "compare-and-swap" with the variable set,
  and "GL_NV_shader_atomic_float" without it where the context has the extension (llvmpipe has
  it: there the two runs take different paths; without it both are CAS);
- every pyramid level equals the CPU reference within 1e-5 per voxel (the tolerance of
  TestVoxelizerMethods.cxx), and equals the atomic-float path's within the same (measured: CAS vs
  CPU 5.4e-7, CAS vs atomic float 1.8e-7 at most: float sums in another order).
Usage: TestVoxelizerCAS.py [egl|osmesa]"""
import os
import sys

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

import particleao

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
TOLERANCE = 1e-5  # max |difference| per voxel, as TestVoxelizerMethods.cxx
VARIABLE = "PARTICLEAO_NO_ATOMIC_FLOAT"


def read(reader, name):
    """The particles of a bundled file (the project's reader: radius array "radius")."""
    reader.SetFileName(os.path.join(DATA, name))
    reader.Update()
    return reader.GetOutput()


def voxelize(poly, backend, method, cas):
    """Levels (list of numpy arrays) and field data of one run; `cas` sets the variable."""
    if cas:
        os.environ[VARIABLE] = "1"
    else:
        os.environ.pop(VARIABLE, None)
    try:
        vox = particleao.vtkParticleVoxelizer()
        vox.SetInputData(poly)
        vox.SetResolution(64)
        getattr(vox, "SetBackendTo" + backend)()
        getattr(vox, "SetMethodTo" + method)()
        vox.Update()
    finally:
        os.environ.pop(VARIABLE, None)
    levels = vox.GetOutputDataObject(1)
    values = [vtk_to_numpy(levels.GetBlock(i).GetPointData().GetScalars()).astype(float)
              for i in range(levels.GetNumberOfBlocks())]
    fd = vox.GetOutput().GetFieldData()
    field = {name: fd.GetAbstractArray(name).GetValue(0)
             for name in ("backend_used", "method_used", "atomics_used")
             if fd.GetAbstractArray(name) is not None}
    return values, field


def worst(a, b):
    if len(a) != len(b) or any(x.shape != y.shape for x, y in zip(a, b)):
        return float("inf")
    return max(float(np.max(np.abs(x - y))) for x, y in zip(a, b))


def main():
    api = sys.argv[1] if len(sys.argv) > 1 else "egl"
    context = particleao.vtkParticleGLContext.GetGlobal()
    getattr(context, "SetAPITo" + {"egl": "EGL", "osmesa": "OSMesa"}[api])()
    if not context.Initialize():
        print("no %s context (%s): skipped" % (api, context.GetFailureReason()))
        return 125
    has_float = context.HasAtomicFloat()
    print("%s: %s, GL_NV_shader_atomic_float %s" % (api, context.GetRendererString(),
                                                  "present" if has_float else "absent"))
    failures = 0
    if not has_float:
        print("note: without GL_NV_shader_atomic_float every run takes the compare-and-swap path")

    # (data, GPU method, CPU reference's method). data.powerlaw (radii 0.5 to 82): the GPU Gather
    # splits, scattering the large particles; the CPU reference scatters there (gathering reads
    # every particle for every voxel), as in TestVoxelizerMethods.cxx.
    rho = read(particleao.vtkParticlePDBReader(), "rho.pdb")
    powerlaw = read(particleao.vtkParticleLAMMPSDataReader(), "data.powerlaw")
    references = {"rho.pdb": voxelize(rho, "CPU", "Gather", cas=False)[0],
                  "data.powerlaw": voxelize(powerlaw, "CPU", "Scatter", cas=False)[0]}
    cases = [("rho.pdb", rho, "Scatter"), ("rho.pdb", rho, "ScatterSorted"),
             ("data.powerlaw", powerlaw, "Gather")]
    for name, poly, method in cases:
        cpu = references[name]
        cas, cas_field = voxelize(poly, "GPU", method, cas=True)
        flt, flt_field = voxelize(poly, "GPU", method, cas=False)
        label = "%s %s (%s)" % (name, method, cas_field.get("method_used"))
        checks = [
            (cas_field.get("backend_used") == "GPU", "CAS run on the GPU"),
            (cas_field.get("atomics_used") == "compare-and-swap",
             "atomics_used with %s=1: %r" % (VARIABLE, cas_field.get("atomics_used"))),
            (flt_field.get("atomics_used") ==
             ("GL_NV_shader_atomic_float" if has_float else "compare-and-swap"),
             "atomics_used without the variable: %r" % flt_field.get("atomics_used")),
        ]
        d_cpu, d_float = worst(cas, cpu), worst(cas, flt)
        checks += [(d_cpu <= TOLERANCE, "CAS vs CPU max |diff| %.3g" % d_cpu),
                   (d_float <= TOLERANCE, "CAS vs atomic float max |diff| %.3g" % d_float),
                   (float(cpu[0].sum()) > 0.0, "level 0 not all zero")]
        print("%s: %d levels, CAS vs CPU max |diff| %.3g, CAS vs atomic float %.3g, mean density "
              "%.5f" % (label, len(cas), d_cpu, d_float, float(cas[0].mean())))
        for ok, what in checks:
            if not ok:
                print("FAIL %s: %s" % (label, what))
                failures += 1
    print("failures:", failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
