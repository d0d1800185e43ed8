"""VTK's own ambient occlusion, the peer of vtkParticleAOMapper in BenchmarkAO.py and
BenchmarkAOSetting.py: vtkOpenGLSphereMapper impostors, white, lit by ambient light only (the
colour is A), under a vtkSSAOPass without blur."""
import vtk


def white_spheres(poly):
    """A vtkOpenGLSphereMapper of `poly`'s points with the "radius" array as their radii (the
    mapper reads its scale array as float: a float copy on a shallow copy of `poly`)."""
    scale = vtk.vtkFloatArray()
    scale.DeepCopy(poly.GetPointData().GetArray("radius"))
    scale.SetName("radius_f")
    copy = vtk.vtkPolyData()
    copy.ShallowCopy(poly)
    copy.GetPointData().AddArray(scale)
    mapper = vtk.vtkOpenGLSphereMapper()
    mapper.SetInputData(copy)
    mapper.SetScaleArray("radius_f")
    mapper.ScalarVisibilityOff()
    return mapper


def ambient_white(actor, renderer):
    """Colour = the ambient term only, white: the rendered grey is A."""
    prop = actor.GetProperty()
    prop.SetColor(1, 1, 1)
    prop.SetAmbient(1.0)
    prop.SetDiffuse(0.0)
    prop.SetSpecular(0.0)
    renderer.SetAmbient(1, 1, 1)


def ssao_pass(radius, kernel):
    """vtkSSAOPass of `radius` (world units) and `kernel` samples, no blur, over VTK's steps."""
    ssao = vtk.vtkSSAOPass()
    ssao.SetRadius(radius)
    ssao.SetKernelSize(kernel)
    ssao.BlurOff()
    ssao.SetDelegatePass(vtk.vtkRenderStepsPass())
    return ssao
