#!/usr/bin/env python3
"""ParticleAO's module graph, read from the vtk.module files (README.md, ARCHITECTURE).

    Utilities/module_graph.py            # the graph as a Mermaid flowchart (text)
    Utilities/module_graph.py --check    # also: no module includes another's Private/ header

An edge A --> B: module A DEPENDS on B (public: B's headers are in A's); A -.-> B: a
PRIVATE_DEPENDS. VTK's and ParaView's modules are listed per module, not drawn. --check exits 1
naming every #include of a header that sits in another module's Private/ folder (each module's
Private/ is on its own include path only; what two modules share is a documented header of the
owning module).
"""
import os
import re
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP = {"build", "Testing", "Data", "Utilities", ".git", ".venv"}


def module_files():
    for root, dirs, files in os.walk(TOP):
        rel = os.path.relpath(root, TOP)
        if rel.split(os.sep)[0] in SKIP or rel.split(os.sep)[0].startswith("build"):
            dirs[:] = []
            continue
        if "vtk.module" in files:
            yield root, os.path.join(root, "vtk.module")


def parse(path):
    """The vtk.module's keywords and their arguments (one per line)."""
    entries, key = {}, None
    for line in open(path, encoding="utf-8"):
        if not line.strip():
            continue
        if not line[0].isspace():
            key = line.strip()
            entries[key] = []
        elif key:
            entries[key].append(line.strip())
    return entries


def modules():
    found = {}
    for folder, path in module_files():
        m = parse(path)
        found[m["NAME"][0]] = {
            "folder": os.path.relpath(folder, TOP),
            "depends": m.get("DEPENDS", []),
            "private": m.get("PRIVATE_DEPENDS", []),
            "condition": " ".join(m.get("CONDITION", [])),
            "description": " ".join(m.get("DESCRIPTION", [])),
        }
    return found


def mermaid(mods):
    ids = {name: name.replace("::", "_") for name in mods}
    lines = ["flowchart BT"]
    for name in sorted(mods, key=lambda n: mods[n]["folder"]):
        m = mods[name]
        label = "%s<br/>%s/" % (name, m["folder"])
        if m["condition"]:
            label += "<br/>(if %s)" % m["condition"]
        lines.append('  %s["%s"]' % (ids[name], label))
    for name in sorted(mods):
        for dep in mods[name]["depends"]:
            if dep in mods:
                lines.append("  %s --> %s" % (ids[name], ids[dep]))
        for dep in mods[name]["private"]:
            if dep in mods:
                lines.append("  %s -.-> %s" % (ids[name], ids[dep]))
    return "\n".join(lines)


def external(mods):
    lines = []
    for name in sorted(mods, key=lambda n: mods[n]["folder"]):
        m = mods[name]
        ext = [d for d in m["depends"] if d not in mods]
        prv = [d for d in m["private"] if d not in mods]
        lines.append("- %s: %s%s" % (name, ", ".join(ext) or "-",
                                     "; private " + ", ".join(prv) if prv else ""))
    return "\n".join(lines)


def private_include_violations(mods):
    """(file, header, owner) for every include of another module's Private/ header."""
    folders = {m["folder"]: name for name, m in mods.items()}

    def owner_of(path):  # the module whose folder is the deepest prefix of `path`
        best = None
        for folder, name in folders.items():
            if path == folder or path.startswith(folder + os.sep):
                if best is None or len(folder) > len(folders_inv[best]):
                    best = name
        return best

    folders_inv = {name: folder for folder, name in folders.items()}
    private = {}  # header name -> owning module
    for folder, name in folders.items():
        pdir = os.path.join(TOP, folder, "Private")
        if os.path.isdir(pdir):
            for h in os.listdir(pdir):
                if h.endswith(".h"):
                    private[h] = name
    bad = []
    for folder, name in folders.items():
        for root, dirs, files in os.walk(os.path.join(TOP, folder)):
            rel = os.path.relpath(root, TOP)
            if owner_of(rel) != name:
                continue
            for f in files:
                if not f.endswith((".h", ".cxx")):
                    continue
                text = open(os.path.join(root, f), encoding="utf-8", errors="replace").read()
                for header in re.findall(r'#include\s+"([^"]+)"', text):
                    owner = private.get(os.path.basename(header))
                    if owner and owner != name:
                        bad.append((os.path.join(rel, f), header, owner))
    return bad


def main(argv):
    mods = modules()
    print(mermaid(mods))
    print()
    print("VTK and ParaView modules each uses:")
    print(external(mods))
    if "--check" in argv:
        bad = private_include_violations(mods)
        for path, header, owner in bad:
            print("error: %s includes %s, a Private/ header of %s" % (path, header, owner))
        if bad:
            return 1
        print("check: no module includes another module's Private/ header")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
