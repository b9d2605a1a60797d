#!/usr/bin/env python3
"""Interoperability with real peers (docs/formats.md): files colorscan writes are read by
VTK's readers and by Open3D, and files Open3D writes are read by colorscan; point, face and
color counts (and the colors themselves where both sides keep them) are compared.

usage: peer_read.py COLORSCAN_CLI WORK_DIR    (exit 0 when every check passes)
"""
import os
import re
import subprocess
import sys

import numpy as np
import open3d as o3d
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOInfovis import vtkDelimitedTextReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.util.numpy_support import vtk_to_numpy

CLI, WORK = sys.argv[1], sys.argv[2]
failures = []


def check(name, got, expected):
    ok = got == expected
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {got} (expected {expected})")
    if not ok:
        failures.append(name)


def cli(*args):
    run = subprocess.run([CLI, *args], capture_output=True, text=True)
    if run.returncode != 0:
        raise SystemExit(f"colorscan-cli {' '.join(args)} failed ({run.returncode}): {run.stderr}")
    return run.stdout


def info_counts(path):
    out = cli("info", path)
    return int(re.search(r"points: (\d+)", out).group(1)), int(re.search(r"faces: (\d+)", out).group(1))


# A colored grid mesh with known counts, as a model of colorscan's (written by colorscan from
# an ASCII PLY this script writes: every peer then reads colorscan's own output).
COLS, ROWS = 40, 30
V, F = COLS * ROWS, 2 * (COLS - 1) * (ROWS - 1)
colors = [((7 * i) % 256, (13 * i) % 256, (29 * i) % 256) for i in range(V)]
source = os.path.join(WORK, "grid_source.ply")
with open(source, "w") as f:
    f.write(f"ply\nformat ascii 1.0\nelement vertex {V}\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            f"element face {F}\nproperty list uchar int vertex_indices\nend_header\n")
    for r in range(ROWS):
        for c in range(COLS):
            i = r * COLS + c
            f.write(f"{c * 1.5} {r * 1.5} {0.01 * c * r} {colors[i][0]} {colors[i][1]} {colors[i][2]}\n")
    for r in range(ROWS - 1):
        for c in range(COLS - 1):
            i = r * COLS + c
            f.write(f"3 {i} {i + 1} {i + COLS + 1}\n3 {i} {i + COLS + 1} {i + COLS}\n")

out = {}
for fmt, ext in [("ply", "ply"), ("ply-ascii", "ply"), ("obj", "obj"), ("stl", "stl"), ("stl-ascii", "stl"),
                 ("xyz", "xyz"), ("csv", "csv")]:
    out[fmt] = os.path.join(WORK, f"grid_{fmt}.{ext}")
    cli("export", source, "--out", out[fmt], "--format", fmt, "--no-recenter", "--force")
expected_colors = np.array(colors, dtype=np.uint8)

# --- VTK reads colorscan's files
for fmt in ("ply", "ply-ascii"):
    r = vtkPLYReader()
    r.SetFileName(out[fmt])
    r.Update()
    poly = r.GetOutput()
    check(f"vtk {fmt} points", poly.GetNumberOfPoints(), V)
    check(f"vtk {fmt} faces", poly.GetNumberOfPolys(), F)
    rgb = poly.GetPointData().GetScalars()
    check(f"vtk {fmt} colors", rgb is not None and bool((vtk_to_numpy(rgb) == expected_colors).all()), True)
r = vtkOBJReader()
r.SetFileName(out["obj"])
r.Update()
check("vtk obj points", r.GetOutput().GetNumberOfPoints(), V)
check("vtk obj faces", r.GetOutput().GetNumberOfPolys(), F)
for fmt in ("stl", "stl-ascii"):
    r = vtkSTLReader()  # merges shared corners, as colorscan's reader does
    r.SetFileName(out[fmt])
    r.Update()
    check(f"vtk {fmt} points", r.GetOutput().GetNumberOfPoints(), V)
    check(f"vtk {fmt} faces", r.GetOutput().GetNumberOfPolys(), F)
r = vtkDelimitedTextReader()
r.SetFileName(out["csv"])
r.SetHaveHeaders(True)
r.SetDetectNumericColumns(True)
r.Update()
table = r.GetOutput()
check("vtk csv rows", table.GetNumberOfRows(), V)
check("vtk csv columns", [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())],
      ["x_mm", "y_mm", "z_mm", "red", "green", "blue"])

# --- Open3D reads colorscan's files
def colors_by_position(mesh):
    """Vertex colors keyed by position: Open3D's OBJ reader renumbers the vertices."""
    points = np.round(np.asarray(mesh.vertices), 3)
    rgb = np.round(np.asarray(mesh.vertex_colors) * 255).astype(int)
    return {tuple(p): tuple(c) for p, c in zip(points, rgb)}


expected_by_position = {(round(c * 1.5, 3), round(r * 1.5, 3), round(0.01 * c * r, 3)): colors[r * COLS + c]
                        for r in range(ROWS) for c in range(COLS)}
for fmt in ("ply", "ply-ascii", "obj"):
    m = o3d.io.read_triangle_mesh(out[fmt])
    check(f"open3d {fmt} vertices", len(m.vertices), V)
    check(f"open3d {fmt} triangles", len(m.triangles), F)
    check(f"open3d {fmt} colors", colors_by_position(m) == expected_by_position, True)
m = o3d.io.read_triangle_mesh(out["stl"])
check("open3d stl triangles", len(m.triangles), F)
pc = o3d.io.read_point_cloud(out["xyz"], format="xyz")
check("open3d xyz points", len(pc.points), V)
pc = o3d.io.read_point_cloud(out["ply"])
check("open3d ply as a point cloud", len(pc.points), V)

# --- colorscan reads Open3D's files
mesh = o3d.io.read_triangle_mesh(out["ply"])
mesh.compute_vertex_normals()
for name, kwargs in [("o3d_binary.ply", {}), ("o3d_ascii.ply", {"write_ascii": True}), ("o3d.obj", {}), ("o3d.stl", {})]:
    path = os.path.join(WORK, name)
    o3d.io.write_triangle_mesh(path, mesh, **kwargs)
    points, faces = info_counts(path)
    check(f"colorscan {name} faces", faces, F)
    if not name.endswith(".stl"):  # Open3D's STL has 3 corners a face; colorscan merges them
        check(f"colorscan {name} points", points, V)
    else:
        check(f"colorscan {name} points (merged)", points, V)
cloud = o3d.geometry.PointCloud(mesh.vertices)
cloud.colors = mesh.vertex_colors
cloud.normals = mesh.vertex_normals
for name, kwargs in [("o3d_ascii.pcd", {"write_ascii": True}), ("o3d_binary.pcd", {}),
                     ("o3d_compressed.pcd", {"compressed": True}), ("o3d.xyz", {})]:
    path = os.path.join(WORK, name)
    o3d.io.write_point_cloud(path, cloud, **kwargs)
    check(f"colorscan {name} points", info_counts(path)[0], V)
# Colors of Open3D's compressed PCD, exported by colorscan to PLY and compared.
cli("export", os.path.join(WORK, "o3d_compressed.pcd"), "--out", os.path.join(WORK, "from_pcd.ply"), "--no-recenter",
    "--force")
back = o3d.io.read_point_cloud(os.path.join(WORK, "from_pcd.ply"))
got = np.round(np.asarray(back.colors) * 255).astype(np.uint8)
check("colorscan pcd colors", bool((got == expected_colors).all()), True)
check("colorscan pcd positions", bool(np.allclose(np.asarray(back.points), np.asarray(mesh.vertices), atol=1e-5)), True)

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
