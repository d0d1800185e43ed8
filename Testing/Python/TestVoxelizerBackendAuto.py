"""vtkParticleVoxelizer's Backend Auto uses the GPU only where it is known faster (issue 16):
- on a GL that runs on the CPU (GL_RENDERER llvmpipe, softpipe, swrast, SwiftShader), Auto runs
  the CPU backend, field data backend_reason says so and names the renderer, and the density is
  Backend CPU's bit for bit;
- on another GL, Auto runs the GPU and backend_reason names the renderer;
- Backend GPU and CPU are honoured whatever the GL ("requested"); on a software GL, Backend GPU
  still runs the compute shaders.
Skipped (125) where no GL 4.3 context can be made."""
import os
import sys

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

import particleao
from particleao_testing import check, observe, FAILURES

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))

context = particleao.vtkParticleGLContext.GetGlobal()
if not context.Initialize():
    print("skipped: no OpenGL 4.3 context:", context.GetFailureReason())
    sys.exit(125)
renderer = context.GetRendererString()
software = any(name in renderer.lower() for name in ("llvmpipe", "softpipe", "swrast", "swiftshader"))
print("GL_RENDERER:", renderer, "(software)" if software else "")

reader = particleao.vtkParticlePDBReader()
reader.SetFileName(os.path.join(DATA, "il2.pdb"))
reader.Update()


def run(backend):
    vox = particleao.vtkParticleVoxelizer()
    log = observe(vox)
    vox.SetInputData(reader.GetOutput())
    vox.SetResolution(24)
    getattr(vox, "SetBackendTo" + backend)()
    vox.Update()
    fd = vox.GetOutput().GetFieldData()
    fields = {n: fd.GetAbstractArray(n).GetValue(0) for n in ("backend_used", "backend_reason")}
    check(not log["errors"] and not log["warnings"], "%s: no message %s" % (backend, log["errors"][:1]))
    print(backend, fields)
    return vtk_to_numpy(vox.GetOutput().GetPointData().GetArray("density")).copy(), fields


auto, auto_fields = run("Auto")
cpu, cpu_fields = run("CPU")
gpu, gpu_fields = run("GPU")
if software:
    check(auto_fields["backend_used"] == "CPU", "Auto on %s: the CPU" % renderer)
    check("runs on the CPU" in auto_fields["backend_reason"] and renderer in auto_fields["backend_reason"],
          "Auto: backend_reason says why and names the renderer: %r" % auto_fields["backend_reason"])
    check(np.array_equal(auto, cpu), "Auto = Backend CPU bit for bit")
else:
    check(auto_fields["backend_used"] == "GPU", "Auto on %s: the GPU" % renderer)
    check(auto_fields["backend_reason"].startswith("Auto: GPU") and renderer in auto_fields["backend_reason"],
          "Auto: backend_reason names the renderer: %r" % auto_fields["backend_reason"])
check(cpu_fields == {"backend_used": "CPU", "backend_reason": "requested"}, "Backend CPU: requested")
check(gpu_fields == {"backend_used": "GPU", "backend_reason": "requested"}, "Backend GPU: requested, on any GL")
check(float(np.abs(gpu - cpu).max()) <= 1e-5, "GPU and CPU agree to 1e-5")
sys.exit(1 if FAILURES else 0)
