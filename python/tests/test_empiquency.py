"""The Python package against the command line, real meshes and bad input."""

import _thread
import json
import threading
import time

import numpy as np
import pytest
import trimesh

import empiquency as emq


def bits(a):
    return np.ascontiguousarray(a).view(np.uint64)


def test_the_same_mesh_gives_the_same_bits_as_the_command_lines_npy_export(david, empiq, tmp_path):
    empiq("decompose", david, "-o", tmp_path / "cli.emq", "--quiet")
    empiq("export", tmp_path / "cli.emq", "-o", tmp_path / "cli.npy", "--quiet")
    exported = np.load(tmp_path / "cli.npy")
    V, F = emq.load_mesh(david)
    d = emq.decompose(V, F)
    assert d.imfs.shape[0] >= 2
    # The export holds the IMFs, then the residual.
    assert exported.shape == (d.imfs.shape[0] + 1, len(V))
    assert np.array_equal(bits(exported[:-1]), bits(d.imfs))
    assert np.array_equal(bits(exported[-1]), bits(d.residual))


def test_an_emq_written_by_either_side_loads_in_the_other(david, empiq, tmp_path):
    V, F = emq.load_mesh(david)
    d = emq.decompose(V, F, stop="fixed:4", max_imfs=3)
    d.save(tmp_path / "py.emq")
    info = json.loads(empiq("info", tmp_path / "py.emq", "--json").stdout)
    assert info["channels"][0]["imf_count"] == d.imfs.shape[0] == 3
    assert info["options"]["stop"] == "fixed:4"
    assert info == d.info | {"provenance": info["provenance"]}

    empiq("decompose", david, "-o", tmp_path / "cli.emq", "--stop", "fixed:4", "--max-imfs", "3", "--quiet")
    back = emq.load(tmp_path / "cli.emq")
    assert np.array_equal(bits(back.imfs), bits(d.imfs))
    assert np.array_equal(back.faces, F)


def test_reconstruct_returns_the_input_mesh_and_weights_the_imfs(planet_small):
    V, F = emq.load_mesh(planet_small)
    d = emq.decompose(V, F)
    k = d.imfs.shape[0]
    assert k >= 2
    scale = np.abs(V).max()
    assert np.abs(d.reconstruct() - V).max() <= 1e-12 * scale
    # Dropping every IMF leaves the residual's shape; a dict and a list of
    # gains are the same weighting; a selection is gains of 0 and 1.
    smooth = d.reconstruct(imfs=[])
    assert np.abs(smooth - V).max() > 1e-6 * scale
    gains = [2.0] + [1.0] * (k - 1)
    assert np.array_equal(d.reconstruct(gains={1: 2.0}), d.reconstruct(gains=gains))
    assert np.array_equal(d.reconstruct(imfs=list(range(2, k + 1))), d.reconstruct(gains={1: 0.0}))
    with pytest.raises(emq.OptionError, match=f"has {k} IMFs"):
        d.reconstruct(imfs=[k + 1])


def test_filter_matches_the_command_line(planet_small, empiq, tmp_path):
    V, F = emq.load_mesh(planet_small)
    d = emq.decompose(V, F)
    d.save(tmp_path / "p.emq")
    empiq("filter", tmp_path / "p.emq", "-o", tmp_path / "smooth.ply", "--laplacian", "10", "--quiet")
    cli, _ = emq.load_mesh(tmp_path / "smooth.ply")
    mine = d.filter(laplacian=10, lam=0.5)
    assert mine.shape == V.shape
    assert np.abs(mine - cli).max() <= 1e-12 * np.abs(V).max()
    assert np.abs(mine - V).max() > 0


def test_every_exception_type_is_raised_by_real_bad_input(planet_small, tmp_path):
    V, F = emq.load_mesh(planet_small)
    # A non-manifold mesh: a third face on the first face's first edge.
    fin = np.vstack([F, [[F[0, 0], F[0, 1], F[5, 2]]]])
    with pytest.raises(emq.MeshError, match="non-manifold edge"):
        emq.decompose(V, fin)
    with pytest.raises(emq.MeshError, match="face 3"):
        bad = F.copy()
        bad[3, 1] = len(V) + 7
        emq.decompose(V, bad)
    nan = V.copy()
    nan[5, 2] = np.nan
    with pytest.raises(emq.MeshError, match="5"):
        emq.decompose(nan, F)
    # A malformed file names its line.
    broken = tmp_path / "broken.obj"
    broken.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 banana\n")
    with pytest.raises(emq.FormatError, match="broken.obj"):
        emq.load_mesh(broken)
    with pytest.raises(emq.OptionError, match="stop"):
        emq.decompose(V, F, stop="bogus:1")
    with pytest.raises(emq.OptionError):
        emq.decompose(V, F, envelope="spline")
    # A setting the chosen envelope or method does not take is refused.
    with pytest.raises(emq.OptionError, match="biharmonic"):
        emq.decompose(V, F, envelope="kriging-linear", solver="direct")
    with pytest.raises(emq.OptionError, match="relax method"):
        emq.parametrize(V, F, eta=0.3)
    # A truncated .emq.
    d = emq.decompose(V, F)
    d.save(tmp_path / "whole.emq")
    data = (tmp_path / "whole.emq").read_bytes()
    (tmp_path / "cut.emq").write_bytes(data[: len(data) // 2])
    with pytest.raises(emq.EmqError, match="cut.emq"):
        emq.load(tmp_path / "cut.emq")
    for error in (emq.MeshError, emq.FormatError, emq.OptionError, emq.EmqError):
        assert issubclass(error, ValueError)


def test_check_lists_the_problems_with_their_indices(planet_small):
    V, F = emq.load_mesh(planet_small)
    good = emq.check(V, F)
    assert good.ok and good.genus == 0 and good.problems == []
    bad = emq.check(V, F[:-1])
    assert not bad.ok
    assert bad.problems and any(ch.isdigit() for ch in " ".join(bad.problems))
    # Open, but still decomposable on the surface.
    assert bad.decomposable and bad.surface_problems == []


def test_a_mesh_that_is_not_genus_0_decomposes_on_its_surface(torus, empiq, tmp_path):
    V, F = emq.load_mesh(torus)
    report = emq.check(V, F)
    assert not report.ok and report.decomposable and report.genus == 1
    d = emq.decompose(V, F)
    assert d.sphere is None
    assert d.info["topology"]["genus"] == 1
    assert d.info["options"]["domain"] == "surface"
    assert len(d.imfs) >= 1
    x = np.linalg.norm(V - np.array(d.info["signal"]["centre"]), axis=1)
    assert np.abs(d.imfs.sum(axis=0) + d.residual - x).max() <= 1e-12 * np.abs(x).max()
    assert np.abs(d.reconstruct() - V).max() <= 1e-9
    # The same bits as the command line's.
    empiq("decompose", str(torus), "-o", str(tmp_path / "t.emq"), "-q")
    assert np.array_equal(bits(emq.load(tmp_path / "t.emq").imfs), bits(d.imfs))
    # Settings that need a sphere are refused, naming the shape.
    with pytest.raises(emq.OptionError, match="genus 1"):
        emq.decompose(V, F, method="tutte")
    with pytest.raises(emq.OptionError, match="great-circle"):
        emq.decompose(V, F, envelope="kriging-linear")


def test_parametrize_maps_onto_the_sphere_without_flips(planet_small):
    V, F = emq.load_mesh(planet_small)
    S, report = emq.parametrize(V, F)
    assert S.shape == V.shape
    assert np.allclose(np.linalg.norm(S, axis=1), 1.0, atol=1e-12)
    assert report.flips == 0
    assert report.method == "conformal"
    assert 0 <= report.mean_angle_distortion_deg <= report.max_angle_distortion_deg
    assert report.details["quality"]["flipped_triangles"] == 0
    S2, report2 = emq.parametrize(V, F, method="tutte")
    assert report2.method == "tutte"
    # A given sphere is used as it is.
    d = emq.decompose(V, F, sphere=S2)
    assert np.abs(d.sphere - S2).max() < 1e-15


def test_trimesh_input_works_with_the_vertex_order_kept(david):
    mesh = trimesh.load(david, process=False)
    V, F = emq.load_mesh(david)
    assert np.array_equal(mesh.vertices, V)
    a = emq.decompose(mesh)
    b = emq.decompose(V, F)
    assert np.array_equal(bits(a.imfs), bits(b.imfs))
    assert emq.check(mesh).ok


def test_xyz_channels_have_their_own_imfs(planet_small):
    V, F = emq.load_mesh(planet_small)
    d = emq.decompose(V, F, signal="xyz")
    assert list(d.channels) == ["x", "y", "z"]
    with pytest.raises(emq.OptionError, match="channels"):
        d.imfs
    for channel in d.channels.values():
        assert channel.imfs.shape[1] == len(V)
    assert np.abs(d.reconstruct() - V).max() <= 1e-12 * np.abs(V).max()


def test_an_ensemble_is_reproducible_from_its_seed_and_exactly_complete(planet_small):
    V, F = emq.load_mesh(planet_small)
    runs = [emq.decompose(V, F, ensemble="ceemdan:3:0.1", seed=seed, threads=t) for seed, t in [(4, 1), (4, 2), (5, 2)]]
    ensemble = runs[0].info["options"]["ensemble"]
    assert ensemble["method"] == "ceemdan" and ensemble["trials"] == 3 and ensemble["seed"] == 4
    assert np.array_equal(runs[0].imfs, runs[1].imfs) and not np.array_equal(runs[0].imfs, runs[2].imfs)
    radius = np.linalg.norm(V - np.asarray(runs[0].info["signal"]["centre"]), axis=1)
    assert np.abs(runs[0].imfs.sum(axis=0) + runs[0].residual - radius).max() <= 1e-12 * radius.max()
    assert all(imf["ensemble_spread"] >= 0 for imf in runs[0].info["channels"][0]["imfs"])
    with pytest.raises(emq.OptionError, match="give ensemble too"):
        emq.decompose(V, F, seed=3)


def test_values_signal_and_options_by_their_command_line_names(planet_small):
    V, F = emq.load_mesh(planet_small)
    height = V[:, 2].copy()
    d = emq.decompose(V, F, signal=height, stop="fixed:2", max_imfs=2, solver="direct", max_memory="2G")
    options = d.info["options"]
    assert options["stop"] == "fixed:2" and options["max_imfs"] == 2 and options["solver"] == "direct"
    assert np.abs(d.imfs.sum(axis=0) + d.residual - height).max() <= 1e-12
    with pytest.raises(emq.OptionError, match="does not describe positions"):
        d.reconstruct()


def test_imfs_are_read_only_views_of_the_result(planet_small):
    V, F = emq.load_mesh(planet_small)
    d = emq.decompose(V, F)
    imfs = d.imfs
    assert imfs.base is d and d.residual.base is d
    assert not imfs.flags.writeable
    with pytest.raises(ValueError):
        imfs[0, 0] = 1.0
    # The view outlives the name of the result.
    del d
    assert np.isfinite(imfs).all()


def test_progress_is_called_before_every_sift(planet_small):
    V, F = emq.load_mesh(planet_small)
    calls = []
    d = emq.decompose(V, F, progress=lambda imf, sift, extrema: calls.append((imf, sift, extrema)))
    sifts = sum(row["sifts"] for row in d.info["channels"][0]["imfs"])
    assert len(calls) == sifts
    assert calls[0][:2] == (1, 1) and calls[0][2] > 0


def test_the_gil_is_released_while_it_decomposes(planet):
    # Each step of the counter gives up the GIL (sleep(0)) and must take it
    # back, so it can only advance while the decomposition runs without it.
    V, F = emq.load_mesh(planet)
    steps = [0]
    running = threading.Event()
    done = threading.Event()

    def count():
        running.set()
        while not done.is_set():
            steps[0] += 1
            time.sleep(0)

    worker = threading.Thread(target=count)
    worker.start()
    running.wait()
    before = steps[0]
    emq.decompose(V, F)
    during = steps[0] - before
    done.set()
    worker.join()
    assert during > 100, f"the counter advanced {during} times during the call"


def test_an_interrupt_stops_it_at_the_next_sift(planet_small):
    V, F = emq.load_mesh(planet_small)
    seen = []

    def progress(imf, sift, extrema):
        seen.append(sift)
        if len(seen) == 2:
            _thread.interrupt_main()  # as Ctrl-C does

    with pytest.raises(KeyboardInterrupt):
        emq.decompose(V, F, progress=progress)
    assert len(seen) == 2

    def failing(imf, sift, extrema):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        emq.decompose(V, F, progress=failing)


def test_help_is_useful():
    assert "signal" in emq.decompose.__doc__ and "Ctrl-C" in emq.decompose.__doc__
    assert emq.Decomposition.reconstruct.__doc__


def test_the_example_script_plots_and_saves_an_enhanced_mesh(david, tmp_path):
    import pathlib
    import subprocess
    import sys

    script = pathlib.Path(__file__).resolve().parents[1] / "examples" / "enhance.py"
    done = subprocess.run([sys.executable, script, david, tmp_path], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "imf1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    enhanced = trimesh.load(tmp_path / "enhanced.ply", process=False)
    V, F = emq.load_mesh(david)
    assert enhanced.vertices.shape == V.shape
    assert np.array_equal(enhanced.faces, F)
    assert np.abs(enhanced.vertices - V).max() > 0


def test_the_readme_python_example_runs(tmp_path):
    import os
    import pathlib

    root = pathlib.Path(__file__).resolve().parents[2]
    readme = (root / "README.md").read_text()
    block = readme.split("```python\n", 1)[1].split("```", 1)[0]
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "planet.obj").symlink_to(root / "data" / "planet.obj")
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        scope = {}
        exec(compile(block, "README.md", "exec"), scope)
    finally:
        os.chdir(cwd)
    d = emq.load(tmp_path / "planet.emq")
    assert np.array_equal(bits(d.imfs), bits(scope["d"].imfs))
    assert np.abs(scope["sharp"] - scope["V"]).max() > 0


def test_the_type_stubs_are_installed_and_cover_the_functions():
    import pathlib

    stub = pathlib.Path(emq.__file__).with_name("__init__.pyi").read_text()
    for name in ["load_mesh", "check", "parametrize", "decompose", "load", "Decomposition", "MeshError", "EmqError"]:
        assert name in stub, name
        assert getattr(emq, name).__doc__, name


def test_selections_in_the_command_lines_syntax_read_as_it_reads_them(planet_small):
    V, F = emq.load_mesh(planet_small)
    d = emq.decompose(V, F)
    k = d.imfs.shape[0]
    assert np.array_equal(d.reconstruct(imfs="2.."), d.reconstruct(imfs=list(range(2, k + 1))))
    assert np.array_equal(d.reconstruct(gains="1=2"), d.reconstruct(gains={1: 2.0}))
    with pytest.warns(UserWarning, match=f"so 1-{k + 5} means"):
        clamped = d.reconstruct(imfs=f"1-{k + 5}")
    assert np.array_equal(clamped, d.reconstruct())
    with pytest.raises(emq.OptionError, match="numbered from 1"):
        d.reconstruct(imfs="0")
    assert np.array_equal(d.filter(imfs="1"), d.filter(imfs=[1]))
