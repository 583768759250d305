"""Decompose a real mesh, plot its first IMF and save an enhanced copy.

    python python/examples/enhance.py MESH [OUT_DIR]

Writes OUT_DIR/imf1.png (IMF 1 over the parameter sphere's longitude and
latitude, with matplotlib) and OUT_DIR/enhanced.ply (IMF 1 doubled, with
trimesh). Without MESH it uses the bundled planet.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import trimesh

import empiquency as emq

root = pathlib.Path(__file__).resolve().parents[2]
mesh_path = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "data" / "planet.obj"
out = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else pathlib.Path("empiq-python-demo")
out.mkdir(parents=True, exist_ok=True)

V, F = emq.load_mesh(mesh_path)
d = emq.decompose(V, F, progress=lambda imf, sift, extrema: print(f"IMF {imf}, sift {sift}: {extrema} extrema", end="\r"))
print(f"\n{d}")

# IMF 1 on the sphere's longitude and latitude.
S = d.sphere
longitude = np.degrees(np.arctan2(S[:, 1], S[:, 0]))
latitude = np.degrees(np.arcsin(np.clip(S[:, 2], -1.0, 1.0)))
imf1 = d.imfs[0]
limit = np.abs(imf1).max()
fig, ax = plt.subplots(figsize=(8, 4))
dots = ax.scatter(longitude, latitude, c=imf1, s=2, cmap="RdBu_r", vmin=-limit, vmax=limit)
fig.colorbar(dots, ax=ax, label="IMF 1")
ax.set(xlabel="longitude (°)", ylabel="latitude (°)", title=f"IMF 1 of {mesh_path.name}")
fig.savefig(out / "imf1.png", dpi=120)

# Twice the finest layer, everything else as it is.
enhanced = trimesh.Trimesh(d.reconstruct(gains={1: 2.0}), F, process=False)
enhanced.export(out / "enhanced.ply")
print(f"wrote {out / 'imf1.png'} and {out / 'enhanced.ply'}")
