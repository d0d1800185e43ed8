"""Reporting: numbers, markdown tables, the machine, and a report that prints and keeps its lines
(for --markdown)."""

import datetime
import os
import platform
import sys

import vtk


def Fmt(x, digits=1):
    """A time or a number for a table: '-' for None, thousands separators from 100 on."""
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    if x >= 100:
        return format(x, ",.0f")
    return ("%%.%df" % digits) % x


def Table(header, rows):
    """A markdown table."""
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] * len(header)) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def CPUModel():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def LoadAverage():
    try:
        return "%.2f %.2f %.2f" % os.getloadavg()
    except OSError:
        return "unknown"


class Report:
    """Emit() prints a line of the report and keeps it; Log() prints progress to stderr only."""

    def __init__(self):
        self.lines = []

    def Emit(self, text=""):
        print(text)
        sys.stdout.flush()
        self.lines.append(text)

    def Log(self, text):
        print("  " + text, file=sys.stderr)
        sys.stderr.flush()

    def Header(self, context=None, vtkNote="vtkPointDensityFilter runs in that build"):
        """Date, machine and load, GL (when a context is given), VTK and the command."""
        self.Emit("- Date: %s" % datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"))
        self.Emit("- Machine: %s, nproc %d (%s); load average at start %s" % (
            CPUModel(), os.cpu_count(), platform.platform(), LoadAverage()))
        if context is not None:
            self.Emit("- GL: %s via %s (LP_NUM_THREADS=%s); atomic float: %s" % (
                context.GetRendererString(), context.GetAPIName(),
                os.environ.get("LP_NUM_THREADS", "unset"),
                "GL_NV_shader_atomic_float" if context.HasAtomicFloat() else "compare-and-swap"))
        self.Emit("- VTK %s (Debian's ParaView 5.11 build: **compiled with assertions on, no NDEBUG**; "
                  "%s); vtkSMPTools backend %s (%d threads)" % (
                      vtk.vtkVersion.GetVTKVersion(), vtkNote, vtk.vtkSMPTools.GetBackend(),
                      vtk.vtkSMPTools.GetEstimatedNumberOfThreads()))
        self.Emit("- Command: `%s`" % " ".join([os.path.basename(sys.executable)] + sys.argv))

    def Write(self, path):
        if path:
            with open(path, "w") as f:
                f.write("\n".join(self.lines) + "\n")
