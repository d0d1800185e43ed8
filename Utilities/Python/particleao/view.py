"""particleao.OffscreenView: one mapper in an off-screen VTK render window, the view that
``python3 -m particleao render`` draws in, and that the tests and benchmarks build the same way.
"""
import vtk


class OffscreenView:
    """A vtkActor drawing `mapper` in one vtkRenderer of an off-screen vtkRenderWindow of `size`
    (width, height). `multisamples`: the window's, by default none (one sample a pixel, so that
    the saved pixels are the mapper's own, e.g. the AO image's grey); None keeps VTK's default.
    `background`: the renderer's colour (None: VTK's default). The parts are attributes: mapper,
    actor, renderer, window."""

    def __init__(self, mapper, size, background=None, multisamples=0):
        self.mapper = mapper
        self.actor = vtk.vtkActor()
        self.actor.SetMapper(mapper)
        self.renderer = vtk.vtkRenderer()
        self.renderer.AddActor(self.actor)
        if background is not None:
            self.renderer.SetBackground(*background)
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        if multisamples is not None:
            self.window.SetMultiSamples(multisamples)
        self.window.AddRenderer(self.renderer)
        self.window.SetSize(*size)

    def turn(self, azimuth=0.0, elevation=0.0, roll=0.0, zoom=1.0):
        """The camera on the data (ResetCamera), turned by `azimuth`, `elevation` and `roll`
        (degrees), on the data again and zoomed by `zoom`. Returns the camera."""
        self.renderer.ResetCamera()
        camera = self.renderer.GetActiveCamera()
        camera.Azimuth(azimuth)
        camera.Elevation(elevation)
        if roll:
            camera.Roll(roll)
        camera.OrthogonalizeViewUp()
        self.renderer.ResetCamera()
        camera.Zoom(zoom)
        return camera
