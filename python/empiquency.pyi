"""Empirical mode decomposition of triangle meshes: detail layers (IMFs) and a
residual that sum back to the shape, numpy arrays in and out, and the same
`.emq` files as the `empiq` command line."""

from os import PathLike
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, PathLike]
_Points = npt.ArrayLike
_Faces = npt.ArrayLike

class MeshError(ValueError):
    """A mesh the library cannot decompose; the message lists the problems with their indices."""

class FormatError(ValueError):
    """A mesh file that cannot be read or parsed (names the file and line or byte)."""

class OptionError(ValueError):
    """A malformed option, or one that cannot run on this input."""

class EmqError(ValueError):
    """An .emq file that is truncated, corrupt or of an unknown version."""

class CheckReport:
    ok: bool
    genus: Optional[int]
    problems: list[str]
    decomposable: bool
    surface_problems: list[str]
    warnings: list[str]
    vertices: int
    faces: int
    components: int

class ParamReport:
    method: str
    flips: int
    mean_angle_distortion_deg: float
    max_angle_distortion_deg: float
    mean_log_area_ratio: float
    iterations: int
    seconds: float
    details: dict[str, Any]

class Channel:
    name: str
    imfs: np.ndarray
    residual: np.ndarray

class Decomposition:
    @property
    def imfs(self) -> np.ndarray:
        """(k, n) float64, IMF 1 (finest) first: a read-only view, no copy."""
    @property
    def residual(self) -> np.ndarray:
        """(n,) float64, a read-only view."""
    @property
    def channels(self) -> dict[str, Channel]: ...
    @property
    def sphere(self) -> Optional[np.ndarray]:
        """(n, 3) unit vectors of the parameter sphere; None for a mesh that is
        not a closed genus-0 surface (decomposed on the surface)."""
    @property
    def vertices(self) -> np.ndarray: ...
    @property
    def faces(self) -> np.ndarray: ...
    @property
    def info(self) -> dict[str, Any]:
        """The dict `empiq info --json` prints."""
    @property
    def imf_counts(self) -> list[int]: ...
    def reconstruct(
        self,
        imfs: Optional[Sequence[int]] = None,
        gains: Optional[Union[Mapping[int, float], Sequence[float]]] = None,
        residual: float = 1.0,
    ) -> np.ndarray:
        """(n, 3) vertices from chosen (numbered from 1) or weighted IMFs."""
    def filter(
        self, imfs: Optional[Sequence[int]] = None, laplacian: int = 10, lam: float = 0.5
    ) -> np.ndarray:
        """(n, 3) vertices with the chosen IMFs (default the finest six) smoothed."""
    def save(self, path: _Path) -> None: ...

def load_mesh(path: _Path, *, weld: Optional[float] = None) -> Tuple[np.ndarray, np.ndarray]:
    """(V, F): float64 (n, 3) vertices and int64 (m, 3) faces of an OBJ, PLY, OFF or STL file."""

def check(v: Any, f: Optional[_Faces] = None) -> CheckReport:
    """Validates (V, F) or a trimesh.Trimesh as `empiq check` does."""

def parametrize(
    v: Any,
    f: Optional[_Faces] = None,
    *,
    method: str = "conformal",
    eta: Optional[float] = None,
    max_iters: Optional[int] = None,
    jacobi: bool = False,
    relax_start: Optional[str] = None,
) -> Tuple[np.ndarray, ParamReport]:
    """(S, report): the (n, 3) unit sphere and the map's quality (report.flips)."""

def decompose(
    v: Any,
    f: Optional[_Faces] = None,
    *,
    signal: Union[str, npt.ArrayLike, None] = None,
    centre: Optional[Tuple[float, float, float]] = None,
    envelope: Optional[str] = None,
    domain: Optional[str] = None,
    envelope_laplacian: Optional[str] = None,
    solver: Optional[str] = None,
    stop: Optional[str] = None,
    max_sifts: Optional[int] = None,
    max_imfs: Optional[int] = None,
    imf_stop: Optional[str] = None,
    max_memory: Union[int, str, None] = None,
    method: Optional[str] = None,
    eta: Optional[float] = None,
    max_iters: Optional[int] = None,
    jacobi: bool = False,
    relax_start: Optional[str] = None,
    sphere: Optional[_Points] = None,
    preset: Optional[str] = None,
    ensemble: Optional[str] = None,
    seed: Optional[int] = None,
    ensemble_noise: Optional[str] = None,
    threads: Optional[int] = None,
    progress: Optional[Callable[[int, int, int], object]] = None,
) -> Decomposition:
    """Decomposes an edge-manifold mesh with the command line's options and defaults
    (a mesh that is not closed genus 0 on the surface, each component on its own)."""

def load(path: _Path) -> Decomposition:
    """Reads an .emq file."""
