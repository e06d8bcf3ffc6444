"""Tests of biodyn_ctrl.dynamics.files.tf_files: JSON, .mat and CSV exports and their readers."""

from __future__ import annotations

import json
import shutil
import subprocess
import warnings

import control
import numpy as np
import pytest
import scipy.io

from biodyn_ctrl import BiodynError, InputFileError, LumpedModel
from biodyn_ctrl.dynamics.files.tf_files import (
    CONVENTIONS,
    export,
    export_csv,
    export_json,
    export_mat,
    read_json,
    read_mat,
    read_response_csv,
)
from biodyn_ctrl.dynamics.frequency_domain.channels import CoefficientPrecisionWarning
from biodyn_ctrl.dynamics.frequency_domain.solve import relative_error, ss_response

OCTAVE = shutil.which("octave-cli") or shutil.which("octave")
THESIS_INPUTS = ["F_feet", "F_hands"]
THESIS_OUTPUTS = ["a_head", "x_lower_torso", "v_right_foot"]


@pytest.fixture(scope="module")
def thesis_sys() -> control.StateSpace:
    from biodyn_ctrl.body.standing import thesis_model

    return thesis_model().to_statespace("force")


@pytest.fixture
def oscillator() -> control.StateSpace:
    m, k, c = 2.0, 800.0, 4.0
    return control.ss(
        [[0.0, 1.0], [-k / m, -c / m]],
        [[0.0], [1.0 / m]],
        [[1.0, 0.0], [-k / m, -c / m]],
        [[0.0], [1.0 / m]],
        inputs=["F_m"],
        outputs=["x_m", "a_m"],
        states=["x_m", "v_m"],
        name="oscillator",
    )


def _grid(sys: control.StateSpace) -> np.ndarray:
    """The mode band over which exports are judged: half an octave below the lowest mode to above the highest."""
    modes = np.abs(np.linalg.eigvals(sys.A))
    return np.logspace(np.log10(modes.min() / np.sqrt(2)), np.log10(np.sqrt(2) * modes.max()), 300)  # rad/s


def _sub(sys, inputs, outputs):
    return sys[[sys.output_labels.index(o) for o in outputs], [sys.input_labels.index(i) for i in inputs]]


def _quiet(func, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CoefficientPrecisionWarning)
        return func(*args, **kwargs)


@pytest.mark.parametrize("writer, reader, suffix", [(export_json, read_json, "json"), (export_mat, read_mat, "mat")])
def test_thesis_round_trip_reproduces_the_response(thesis_sys, tmp_path, writer, reader, suffix):
    path = _quiet(writer, thesis_sys, tmp_path / f"tf.{suffix}", THESIS_INPUTS, THESIS_OUTPUTS)
    back = reader(path)
    assert back.nstates == 30
    assert back.input_labels == THESIS_INPUTS and back.output_labels == THESIS_OUTPUTS
    assert back.state_labels == thesis_sys.state_labels
    omega = _grid(thesis_sys)
    expected = ss_response(_sub(thesis_sys, THESIS_INPUTS, THESIS_OUTPUTS), omega)
    assert relative_error(ss_response(back, omega), expected) < 1e-6
    np.testing.assert_array_equal(back.A, thesis_sys.A)  # exact, not just close
    # The channels read back carry the same forms and the measured errors.
    channels = reader(path, channels=True)
    assert set(channels) == {(i, o) for i in THESIS_INPUTS for o in THESIS_OUTPUTS}
    for (inp, out), ch in channels.items():
        reference = ss_response(_sub(thesis_sys, [inp], [out]), omega)[0, 0]
        assert relative_error(ch.response(omega), reference) == pytest.approx(ch.coefficient_error, rel=0.5, abs=1e-9)
        assert ch.unit.endswith("/N")


def test_thesis_csv_round_trip(thesis_sys, tmp_path):
    f = np.logspace(-0.3, 1.6, 120)
    path = export_csv(thesis_sys, tmp_path / "frf.csv", THESIS_INPUTS, THESIS_OUTPUTS, freqs_hz=f)
    frd = read_response_csv(path)
    assert frd.input_labels == THESIS_INPUTS and frd.output_labels == THESIS_OUTPUTS
    np.testing.assert_allclose(frd.frequency, 2 * np.pi * f, rtol=1e-15)
    expected = ss_response(_sub(thesis_sys, THESIS_INPUTS, THESIS_OUTPUTS), 2 * np.pi * f)
    assert relative_error(np.asarray(frd.frdata), expected) < 1e-6
    header = path.read_text().splitlines()[0].split(",")
    assert header[0] == "frequency (Hz)"
    assert "|a_head/F_feet| ((m/s^2)/N)" in header and "phase a_head/F_feet (deg)" in header
    assert "Re x_lower_torso/F_hands (m/N)" in header and "Im v_right_foot/F_feet ((m/s)/N)" in header
    assert len(header) == 1 + 4 * 6


def test_csv_amplitude_and_phase_columns(oscillator, tmp_path):
    path = export_csv(oscillator, tmp_path / "o.csv", "F_m", "x_m", freqs_hz=[1.0, 100.0])  # a list: these two points
    rows = [line.split(",") for line in path.read_text().splitlines()]
    amp, phase = float(rows[1][1]), float(rows[2][2])
    s = 2j * np.pi
    assert amp == pytest.approx(1 / abs(2 * s**2 + 4 * s + 800), rel=1e-12)
    assert -180.0 < phase < -170.0  # well above resonance (3.2 Hz) a mass line lags by almost 180°


def test_json_contents_oscillator(oscillator, tmp_path):
    doc = json.loads(export_json(oscillator, tmp_path / "o.json").read_text())
    assert doc["conventions"] == CONVENTIONS and "s in rad/s, time in s" in doc["conventions"]
    assert doc["inputs"] == [{"name": "F_m", "unit": "N"}]
    assert doc["outputs"] == [{"name": "x_m", "unit": "m"}, {"name": "a_m", "unit": "m/s^2"}]
    assert [s["name"] for s in doc["state_space"]["states"]] == ["x_m", "v_m"]
    assert doc["state_space"]["A"] == [[0.0, 1.0], [-400.0, -2.0]]
    a_ch = doc["channels"][1]
    assert (a_ch["input"], a_ch["output"], a_ch["unit"]) == ("F_m", "a_m", "(m/s^2)/N")
    np.testing.assert_allclose(a_ch["num"], [0.5, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(a_ch["den"], [1.0, 2.0, 400.0], rtol=1e-12)
    poles = sorted(a_ch["poles"], key=lambda p: p[1])
    np.testing.assert_allclose(poles, [[-1.0, -np.sqrt(399.0)], [-1.0, np.sqrt(399.0)]], rtol=1e-12)
    assert len(a_ch["zeros"]) == 2 and all(len(z) == 2 for z in a_ch["zeros"])
    assert a_ch["gain"] == pytest.approx(0.5) and a_ch["minimal_order"] == 2
    assert a_ch["coefficient_relative_error"] < 1e-12
    fn = np.sqrt(400.0) / (2 * np.pi)  # |pole| = 20 rad/s
    assert doc["check"]["rtol"] == 1e-6
    assert doc["check"]["from_hz"] == pytest.approx(fn / np.sqrt(2)) and doc["check"]["to_hz"] == pytest.approx(
        np.sqrt(2) * fn
    )


def test_mat_layout_for_matlab_and_octave(oscillator, tmp_path):
    path = export_mat(oscillator, tmp_path / "o.mat")
    assert path.read_bytes()[:6] == b"MATLAB"  # v5 header text
    data = scipy.io.loadmat(path)
    assert data["InputName"].dtype == object and data["InputName"].shape == (1, 1)  # a cell array
    assert [str(c[0]) for c in data["OutputName"].ravel()] == ["x_m", "a_m"]
    assert [str(c[0]) for c in data["StateName"].ravel()] == ["x_m", "v_m"]
    assert data["num"].shape == (2, 1) and data["num"][1, 0].shape == (1, 3)  # num{i,j}: row vector
    assert data["p"][0, 0].shape == (2, 1) and np.iscomplexobj(data["p"][0, 0])
    assert data["z"][0, 0].shape == (0, 1)  # x/F has no finite zero
    np.testing.assert_allclose(data["k"], [[0.5], [0.5]])
    assert str(data["Conventions"][0]).startswith("s in rad/s, time in s")
    assert str(data["OutputUnit"][1, 0][0]) == "m/s^2"


def test_lumped_model_accepted_directly(tmp_path):
    model = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 1.0)])
    back = read_json(export_json(model, tmp_path / "m.json", "a_base", "a_m"))
    assert back.input_labels == ["a_base"] and back.state_labels == ["z_m", "zdot_m"]
    assert np.isclose(float(back.dcgain()), 1.0)  # a_m/a_base -> 1 at 0 Hz


def test_export_dispatch_by_suffix_and_format(oscillator, tmp_path):
    assert "channels" in json.loads(export(oscillator, tmp_path / "a.json").read_text())
    assert "A" in scipy.io.loadmat(export(oscillator, tmp_path / "a.MAT"))
    assert (tmp_path / "a.txt").exists() is False
    path = export(oscillator, tmp_path / "a.txt", format="csv", freqs_hz=(1.0, 10.0))
    assert path.read_text().startswith("frequency (Hz)")
    with pytest.raises(BiodynError, match="format = 'xls': unknown export format"):
        export(oscillator, tmp_path / "a.xls", format="xls")
    with pytest.raises(BiodynError, match="cannot tell the format from the suffix"):
        export(oscillator, tmp_path / "a.xlsx")
    with pytest.raises(BiodynError, match="freqs_hz .* not an option of the json export"):
        export(oscillator, tmp_path / "a.json", freqs_hz=(1.0, 2.0))
    with pytest.raises(BiodynError, match="outputs = 'a_head': unknown signal"):
        export(oscillator, tmp_path / "a.json", outputs="a_head")
    with pytest.raises(BiodynError, match="inputs = 'F_x'"):
        export_mat(oscillator, tmp_path / "b.mat", inputs=["F_x"])


def test_export_warns_for_ill_conditioned_channels(thesis_sys, tmp_path):
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        export_json(thesis_sys, tmp_path / "t.json", "F_feet", "a_head")
    doc = json.loads((tmp_path / "t.json").read_text())
    err = doc["channels"][0]["coefficient_relative_error"]
    warned = [w for w in record if issubclass(w.category, CoefficientPrecisionWarning)]
    assert (len(warned) == 1) == (err > 1e-6)


def test_readers_reject_other_files(tmp_path):
    # every refusal names the file; tests/dynamics/test_tf_readback.py covers each kind of damage
    bad_json = tmp_path / "x.json"
    bad_json.write_text('{"hello": 1}')
    with pytest.raises(InputFileError, match=r"x\.json: format = None: not a biodyn_ctrl export"):
        read_json(bad_json)
    bad_mat = tmp_path / "x.mat"
    scipy.io.savemat(bad_mat, {"A": np.eye(2)})
    with pytest.raises(InputFileError, match=r"x\.mat: InputName = None: missing from the \.mat file"):
        read_mat(bad_mat)
    (tmp_path / "text.mat").write_text("hello")
    with pytest.raises(InputFileError, match=r"text\.mat: MAT-file = 'header': is not a MATLAB v5 file"):
        read_mat(tmp_path / "text.mat")
    with pytest.raises(InputFileError, match=r"missing\.mat: file = .*: does not exist"):
        read_mat(tmp_path / "missing.mat")
    bad_csv = tmp_path / "x.csv"
    bad_csv.write_text("f,amp\n1,2\n")
    with pytest.raises(InputFileError, match=r"x\.csv: column 1 = 'f': must be 'frequency \(Hz\)'"):
        read_response_csv(bad_csv)


@pytest.mark.slow
@pytest.mark.skipif(
    OCTAVE is None,
    reason="GNU Octave is not installed (Debian: apt-get install -y --no-install-recommends octave); "
    "the .mat layout is still checked with scipy.io.loadmat by test_mat_layout_for_matlab_and_octave",
)
def test_octave_loads_the_mat_file_and_reproduces_the_response(thesis_sys, tmp_path):
    mat = _quiet(export_mat, thesis_sys, tmp_path / "tf.mat", THESIS_INPUTS, ["a_head", "x_lower_torso"])
    f = np.logspace(0, 1.6, 40)
    np.savetxt(tmp_path / "f.txt", f)
    out = tmp_path / "out.txt"
    script = f"""
d = load('{mat}');
f = load('{tmp_path / "f.txt"}');
assert(iscellstr(d.InputName) && strcmp(d.InputName{{1}}, 'F_feet') && strcmp(d.OutputName{{2}}, 'x_lower_torso'));
assert(numel(d.StateName) == 30 && strcmp(d.StateName{{1}}, 'x_head'));
w = 2*pi*f(:)';
n = rows(d.A);
H = zeros(numel(w), 4);
for k = 1:numel(w)
  G = d.C * ((1i*w(k)*eye(n) - d.A) \\ d.B) + d.D;
  H(k, :) = [G(1,1), G(1,2), G(2,1), G(2,2)];
end
P = polyval(d.num{{1,1}}, 1i*w) ./ polyval(d.den{{1,1}}, 1i*w);
Z = d.k(1,1) * prod(1i*w - d.z{{1,1}}, 1) ./ prod(1i*w - d.p{{1,1}}, 1);
R = [H, P.', Z.'];
fid = fopen('{out}', 'w');
fprintf(fid, '%.17g %.17g\\n', [real(R(:))'; imag(R(:))']);
fclose(fid);
"""
    (tmp_path / "check.m").write_text(script)
    run = subprocess.run(
        [OCTAVE, "--no-gui", "--quiet", "--no-window-system", str(tmp_path / "check.m")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.exists(), run.stderr
    values = np.loadtxt(out)
    result = (values[:, 0] + 1j * values[:, 1]).reshape(6, f.size)  # column-major R(:)
    expected = ss_response(_sub(thesis_sys, THESIS_INPUTS, ["a_head", "x_lower_torso"]), 2 * np.pi * f)
    for column, (i, j) in enumerate([(0, 0), (0, 1), (1, 0), (1, 1)]):
        assert relative_error(result[column], expected[i, j]) < 1e-6
    channel = read_mat(mat, channels=True)[("F_feet", "a_head")]
    np.testing.assert_allclose(result[4], channel.response(2 * np.pi * f), rtol=1e-9)  # Octave's polyval = ours
    np.testing.assert_allclose(result[5], channel.zpk_response(2 * np.pi * f), rtol=1e-9)


@pytest.mark.parametrize("writer, reader, suffix", [(export_json, read_json, "json"), (export_mat, read_mat, "mat")])
def test_read_back_roots_build_a_zpk(tmp_path, writer, reader, suffix):
    """The zeros and poles in the file are exact conjugate pairs, so control.zpk accepts them as read."""
    from biodyn_ctrl.body.standing import standing_model

    body = standing_model().to_statespace(excitation="base", outputs=["a_head", "F_base"])
    path = _quiet(writer, body, tmp_path / f"tf.{suffix}")
    omega = 2 * np.pi * np.geomspace(1.0, 40.0, 40)
    for (inp, out), ch in reader(path, channels=True).items():
        for roots in (ch.zeros, ch.poles):
            np.testing.assert_array_equal(np.sort_complex(roots), np.sort_complex(roots.conj()))
        zpk = control.zpk(ch.zeros, ch.poles, ch.gain)
        reference = ss_response(_sub(body, [inp], [out]), omega)[0, 0]
        assert relative_error(zpk(1j * omega), reference) < max(10 * ch.coefficient_error, 10 * ch.zpk_error, 1e-7)


def test_exporting_every_channel_warns_once(tmp_path):
    from biodyn_ctrl.body.standing import thesis_model

    body = thesis_model().to_statespace("force", outputs=["x_head", "a_head", "x_right_foot"])
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        export(body, tmp_path / "all.mat", inputs=["F_feet", "F_hands", "F_head", "F_right_foot"], rtol=1e-14)
    assert len(record) == 1 and "of 12 channels: the num/den coefficients" in str(record[0].message)
    errors = scipy.io.loadmat(tmp_path / "all.mat")["CoefficientRelativeError"]
    assert errors.shape == (3, 4) and str(record[0].message).startswith(f"{int((errors > 1e-14).sum())} of 12")


def test_read_back_refuses_signal_names_with_a_dot(oscillator, tmp_path):
    """python-control reserves '.' (system.signal); a read-back name with one is a file error, not a ValueError."""
    doc = json.loads(export_json(oscillator, tmp_path / "o.json").read_text())
    doc["inputs"][0]["name"] = "1.5"
    (tmp_path / "dot.json").write_text(json.dumps(doc))
    with pytest.raises(InputFileError, match="must not contain '.'"):
        read_json(tmp_path / "dot.json")
