"""The hexapod model in the conventions of python-control and scipy: FrequencyResponse
(outputs x inputs x frequencies, labels, magnitude/phase, to_control) and
SmallMotionModel.state_space / to_control / to_scipy, checked against python-control's and
numpy's independent evaluations on random models and on the MSU machine."""
import numpy as np
import pytest

import walker
from walker import hexapod

from conftest import make_model, random_model_data

control = pytest.importorskip("control")


@pytest.fixture(scope="module")
def models():
    rng = np.random.default_rng(20261222)
    out = [make_model(random_model_data(rng, N)) for N in (3, 4, 6)]
    out.append(hexapod.build_model(hexapod.msu_hexapod(), 0.17, 0.14)["model"])
    return out


def test_frequency_response_equals_python_control_on_the_state_space(models):
    omega = np.array([0.0, 0.7, 5.0, 63.0, 410.0, 3000.0])
    for model in models:
        for k in (0.0, 35.0, 160.0):
            fr = hexapod.frequency_response(model, k, omega)
            n, m = model.dimension, 3 * model.num_legs
            assert fr.response.shape == (n, m, len(omega))
            resp = model.to_control(k).frequency_response(omega[1:])  # C (iωE − A)⁻¹ B
            ref = np.asarray(getattr(resp, "complex", None) if hasattr(resp, "complex") else resp.response)
            # norm-wise relative error at each frequency (entries span 15 orders of magnitude)
            scale = np.max(np.abs(ref), axis=(0, 1), keepdims=True)
            assert np.max(np.abs(fr.response[:, :, 1:] - ref) / scale) < 1e-9
            # ω = 0: the static response K(k)⁻¹ B_f (python-control's DC gain of the same system)
            if k > 0:
                dc = np.linalg.solve(model.matrices(k)[2], model.input_matrix())
                assert np.allclose(fr.response[:, :, 0], dc, rtol=1e-9, atol=1e-12 * np.abs(dc).max())


def test_frequency_response_layout_labels_magnitude_phase_invariants(models):
    model = models[1]
    omega = np.geomspace(0.5, 500.0, 7)
    fr = hexapod.frequency_response(model, 80.0, omega)
    N = model.num_legs
    np.testing.assert_array_equal(fr.omega, omega)
    np.testing.assert_allclose(fr.frequency_hz, omega / (2 * np.pi))
    np.testing.assert_allclose(fr.magnitude * np.exp(1j * fr.phase), fr.response, rtol=1e-14)
    assert fr.output_labels[:6] == ("q_x", "q_y", "q_z", "q_roll", "q_pitch", "q_yaw")
    assert fr.output_labels[6:9] == ("y_0x", "y_0y", "y_0z") and len(fr.output_labels) == 6 + 3 * N
    assert fr.input_labels[-1] == f"f_{N - 1}z" and len(fr.input_labels) == 3 * N
    assert fr.output_units[3] == "rad" and fr.output_units[-1] == "m"
    assert fr.response[fr.output_index("q_z"), fr.input_index("f_1x"), 3] == fr.response[2, 3, 3]
    with pytest.raises(walker.InvalidArgumentError, match="no output named 'z'"):
        fr.output_index("z")
    with pytest.raises(ValueError):
        fr.response[0, 0, 0] = 0.0                      # read-only
    assert "FrequencyResponse(k=80" in repr(fr)
    # a scalar omega is one frequency
    one = hexapod.frequency_response(model, 80.0, omega[2])
    np.testing.assert_array_equal(one.response[:, :, 0], fr.response[:, :, 2])


def test_frequency_response_to_control_keeps_the_data_and_signal_names(models):
    model = models[0]
    omega = np.array([1.0, 10.0, 100.0])
    fr = hexapod.frequency_response(model, 50.0, omega)
    frd = fr.to_control()
    assert isinstance(frd, control.FrequencyResponseData)
    np.testing.assert_allclose(frd.omega, omega)
    np.testing.assert_allclose(getattr(frd, "frdata", None) if hasattr(frd, "frdata") else frd.fresp, fr.response)
    assert list(frd.input_labels) == list(fr.input_labels)
    assert list(frd.output_labels) == list(fr.output_labels)


def test_state_space_poles_are_the_characteristic_roots(models):
    # eig(A) of the first-order form are the 2n roots of det(Mz² + Dz + K) = 0 (invariant)
    for model in models:
        for k in (0.0, 120.0):
            A, B, C, D = model.state_space(k)
            n = model.dimension
            assert A.shape == (2 * n, 2 * n) and B.shape == (2 * n, 3 * model.num_legs)
            assert C.shape == (n, 2 * n) and D.shape == (n, 3 * model.num_legs) and not D.any()
            poles = np.linalg.eigvals(A)
            roots = np.asarray(hexapod.characteristic_roots(model, k).values)
            # match each root to its nearest pole (relative to the root's modulus)
            for z in roots:
                assert np.min(np.abs(poles - z)) <= 1e-7 * max(1.0, abs(z))


def test_to_scipy_is_the_same_state_space(models):
    signal = pytest.importorskip("scipy.signal")
    model = models[2]
    ss = model.to_scipy(160.0)
    assert isinstance(ss, signal.StateSpace)
    for got, ref in zip((ss.A, ss.B, ss.C, ss.D), model.state_space(160.0)):
        np.testing.assert_array_equal(got, ref)
    sys = model.to_control(160.0)
    assert list(sys.output_labels)[:3] == ["q_x", "q_y", "q_z"]
    assert list(sys.state_labels)[model.dimension] == "dq_x"


def test_bad_arguments_name_the_argument(models):
    model = models[0]
    with pytest.raises(walker.InvalidArgumentError, match="'model'"):
        hexapod.frequency_response("msu", 1.0, [1.0])
    with pytest.raises(walker.InvalidArgumentError, match="'k'"):
        hexapod.frequency_response(model, "fast", [1.0])
    with pytest.raises(walker.InvalidArgumentError, match="'omega'"):
        hexapod.frequency_response(model, 1.0, [[1.0, 2.0]])
    with pytest.raises(walker.InvalidArgumentError, match="'omega'"):
        hexapod.frequency_response(model, 1.0, ["a"])
    with pytest.raises(walker.InvalidArgumentError):
        hexapod.frequency_response(model, 1.0, [-1.0])   # the C++ check: omega >= 0
    with pytest.raises(walker.InvalidArgumentError, match="'k'"):
        model.state_space(float("nan"))
    with pytest.raises(walker.InvalidArgumentError, match="'model'"):
        hexapod.coordinate_labels(3)


def test_gain_arguments_accept_scalars_and_arrays_and_equal_elementwise_calls(models):
    model = models[1]
    ks = np.array([[0.0, 40.0], [160.0, 900.0]])
    deg = hexapod.stability_degree(model, ks)
    st = hexapod.is_stable(model, ks)
    assert deg.shape == (2, 2) and st.shape == (2, 2) and st.dtype == bool
    for idx, k in np.ndenumerate(ks):
        assert deg[idx] == hexapod.stability_degree(model, float(k))   # the scalar call (same code path)
        assert st[idx] == hexapod.is_stable(model, k)
        assert st[idx] == (deg[idx] > 0)                               # definition (invariant)
    assert isinstance(hexapod.stability_degree(model, 80), float)
    assert isinstance(hexapod.is_stable(model, np.float32(80.0)), bool)
    assert hexapod.stability_degree(model, [80.0]).shape == (1,)
    for bad in ("80", [1.0, "x"], 1 + 2j, None, True):
        with pytest.raises(walker.InvalidArgumentError, match="stability_degree: argument 'k'"):
            hexapod.stability_degree(model, bad)
    with pytest.raises(walker.InvalidArgumentError, match="is_stable: argument 'model'"):
        hexapod.is_stable("msu", 1.0)


def test_stability_map_takes_a_scalar_gain_like_a_one_element_list():
    machine = hexapod.msu_hexapod()
    reach, depth = np.linspace(0.12, 0.2, 3), np.linspace(0.08, 0.16, 2)
    one = hexapod.stability_map(machine, reach, depth, gains=40.0, threads=1)
    zero_d = hexapod.stability_map(machine, reach, depth, gains=np.array(40.0), threads=1)
    np.testing.assert_array_equal(zero_d.stability_degree, one.stability_degree)
    ref = hexapod.stability_map(machine, reach, depth, gains=[40.0], threads=1)
    np.testing.assert_array_equal(one.stability_degree, ref.stability_degree)
    with pytest.raises(walker.InvalidArgumentError, match="stability_map: argument 'gains'"):
        hexapod.stability_map(machine, reach, depth, gains="40")
    with pytest.raises(walker.InvalidArgumentError, match="stability_map: argument 'reach'"):
        hexapod.stability_map(machine, ["a"], depth)


def test_build_model_wrong_types_name_the_argument():
    machine = hexapod.msu_hexapod()
    ref = hexapod.build_model(machine, 0.16, 0.15)["model"]
    same = hexapod.build_model(machine, np.float64(0.16), np.array(0.15))["model"]
    np.testing.assert_array_equal(same.matrices(80.0)[2], ref.matrices(80.0)[2])
    for args, name in (((machine, "0.16", 0.15), "reach"), ((machine, 0.16, None), "depth"),
                       ((machine, [0.16, 0.17], 0.15), "reach"), (("msu", 0.16, 0.15), "machine")):
        with pytest.raises(walker.InvalidArgumentError, match=f"build_model: argument '{name}'"):
            hexapod.build_model(*args)


def test_stability_map_to_xarray_is_indexed_like_the_call_in_metres_and_equals_the_model_path():
    xr = pytest.importorskip("xarray")
    machine = hexapod.msu_hexapod()
    reach, depth = np.array([0.12, 0.16, 0.2]), np.array([0.1, 0.14])
    m = hexapod.stability_map(machine, reach, depth, gains=[40.0, 160.0], threads=1)
    ds = m.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds["stability_degree"].dims == ("gain", "reach", "depth")
    assert ds["workspace"].dims == ("reach", "depth") and ds["d_axis"].attrs["units"] == "m"
    assert ds["reach"].attrs["units"] == "m" and ds["stability_degree"].attrs["units"] == "1/s"
    np.testing.assert_array_equal(ds["stability_degree"].values, np.transpose(m.stability_degree, (0, 2, 1)))
    # one point through the model path: build_model + stability_degree (independent of the map's workspace)
    point = dict(gain=160.0, reach=0.16, depth=0.14)
    built = hexapod.build_model(machine, 0.16, 0.14)
    ref = hexapod.stability_degree(built["model"], 160.0)
    assert abs(float(ds["stability_degree"].sel(point)) - ref) <= 1e-9 * max(1.0, abs(ref))
    for name in ("d_axis", "d_out", "d_in"):                # metres, as build_model gives them
        assert abs(float(ds[name].sel(reach=0.16, depth=0.14)) - built[name]) <= 1e-12
    assert ds.attrs["failed_points"] == m.failed_points
