"""Config shape: Optional keys instead of sentinels (old sentinels still mean the same), the
``[surrogate]`` split into ``[mlflow]`` / ``[surrogate.model|train|samples]`` (old flat keys
fail with one line naming the new key), and ``mlflow.tracking_uri`` reaching the registry."""

import subprocess
import sys

import pytest

from lucid_core.config import LucidConfig, load_config
from lucid_core.errors import LucidInputError

# (section, key, the sentinel old files wrote for "none" / "derive")
SENTINELS = [
    ("agent", "max_rate_mbps", "0.0"), ("agent", "max_rate_mbps", "0"), ("agent", "api_key", '""'),
    ("scene", "vlm_api_key", '""'), ("scene", "tag_overrides", '""'), ("eval", "max_drops", "-1"),
    ("problem", "slots", "0"), ("scene", "max_voxel_m", "0.0"), ("scene", "gprim_edge_m", "0.0"),
    ("surrogate.train", "max_steps", "-1"), ("nav", "wall_probe_m", "0.0"),
]


def _get(cfg, dotted):
    node = cfg
    for p in dotted.split("."):
        node = getattr(node, p)
    return node


def _old_file(tmp_path, section, key, value):
    p = tmp_path / "old.toml"
    p.write_text(f"[{section}]\n{key} = {value}\n")
    return p


@pytest.mark.parametrize("section, key, old", SENTINELS)
def test_old_sentinel_in_a_file_reads_as_none(tmp_path, section, key, old):
    cfg = load_config(_old_file(tmp_path, section, key, old))
    assert _get(cfg, f"{section}.{key}") is None


@pytest.mark.parametrize("key", ["scene.max_voxel_m", "nav.wall_probe_m", "eval.max_drops", "problem.slots"])
def test_numeric_keys_can_be_unset_from_the_command_line(key):
    assert _get(load_config(overrides=[f"{key}=none"]), key) is None


def test_string_keys_keep_the_word_none():
    # a file or key could be called that; only "" is the old sentinel of a string key
    assert load_config(overrides=['agent.api_key="none"']).agent.api_key == "none"


@pytest.mark.parametrize("override, field", [("eval.max_drops=-2", "eval.max_drops"),
                                             ("nav.wall_probe_m=-0.5", "nav.wall_probe_m"),
                                             ("problem.slots=-3", "problem.slots")])
def test_values_beside_the_sentinel_are_still_rejected(override, field):
    with pytest.raises(LucidInputError, match=field.replace(".", r"\.")):
        load_config(overrides=[override])


def test_old_sentinels_keep_their_meaning_in_the_readers():
    from lucid_core.agent.guards import limits_from_config
    from lucid_core.problem import OperatingPoint
    from lucid_core.scene.tagging import tag_options
    from lucid_core.scene.usd_io import ingest_options

    old = load_config(overrides=["agent.max_rate_mbps=0.0", "scene.gprim_edge_m=0.0", 'scene.tag_overrides=""',
                                 "problem.slots=0", "radio.cell_size_m=0.25"])
    new = load_config(overrides=["radio.cell_size_m=0.25"])
    derived = limits_from_config(new).max_rate_mbps
    assert derived > 0 and limits_from_config(old).max_rate_mbps == derived  # 0: derive from B, rho_max, ...
    assert limits_from_config(load_config(overrides=["agent.max_rate_mbps=50"])).max_rate_mbps == 50.0
    assert ingest_options(old)["gprim_edge_m"] == ingest_options(new)["gprim_edge_m"] == 0.25  # radio cell
    assert ingest_options(load_config(overrides=["scene.gprim_edge_m=0.1"]))["gprim_edge_m"] == 0.1
    assert tag_options(old)["overrides"] is None
    # the operating point (a hashed record) keeps 0 = as long as the plan needs
    assert OperatingPoint.from_config(old, [0], [1]).slots == OperatingPoint.from_config(new, [0], [1]).slots == 0
    assert OperatingPoint.from_config(load_config(overrides=["problem.slots=12"]), [0], [1]).slots == 12


def test_old_flat_surrogate_keys_fail_with_one_line_naming_each_new_key(tmp_path):
    p = tmp_path / "old.toml"
    p.write_text("[surrogate]\nthreshold = 0.4\nmax_epochs = 5\nmlflow_port = 5001\ngen_samples = 10\n"
                 'tracking_uri = "sqlite:///x.db"\n')
    with pytest.raises(LucidInputError) as e:
        load_config(p)
    msg = str(e.value)
    assert "\n" not in msg and e.value.field == "surrogate"
    for old, new in [("max_epochs", "surrogate.train.max_epochs"), ("mlflow_port", "mlflow.port"),
                     ("gen_samples", "surrogate.samples.count"), ("tracking_uri", "mlflow.tracking_uri")]:
        assert f"surrogate.{old} -> {new}" in msg
    assert "threshold" not in msg  # still a [surrogate] key


def test_every_old_key_names_an_existing_new_key():
    from lucid_core.config.surrogate import LEGACY_KEYS

    cfg = LucidConfig()
    old_flat = {"tracking_uri", "artifact_root", "experiment_name", "model_name", "alias", "mlflow_port",
                "promote_metric", "max_epochs", "max_steps", "patience", "batch_size", "learning_rate",
                "weight_decay", "val_frac", "test_frac", "split_seed", "min_samples", "torch_threads", "seed",
                "tune_threshold", "lr_plateau_patience", "hidden", "cnn_channels", "gnn_layers", "head_hidden",
                "dropout", "global_skip", "global_skip_hidden", "gen_samples", "gen_robots_min", "gen_robots_max",
                "gen_rate_min_mbps", "gen_rate_max_mbps", "gen_planner", "gen_time_limit_s", "gen_batch"}
    assert set(LEGACY_KEYS) == old_flat
    targets = set()
    for new in LEGACY_KEYS.values():
        *parent, leaf = new.split(".")
        assert leaf in type(_get(cfg, ".".join(parent))).model_fields, new
        targets.add(new)
    assert len(targets) == len(old_flat)  # one new key per old key


def test_new_keys_in_the_shipped_file_match_the_model_defaults():
    cfg, defaults = load_config(), LucidConfig()
    assert cfg.surrogate == defaults.surrogate
    assert cfg.mlflow == defaults.mlflow
    assert cfg.eval.max_drops is None and cfg.agent.max_rate_mbps is None and cfg.problem.slots is None


def test_old_flat_key_on_the_command_line_exits_2_with_one_line():
    r = subprocess.run([sys.executable, "-m", "flows.cli.main", "config", "show", "--set", "surrogate.max_epochs=3"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "surrogate.max_epochs -> surrogate.train.max_epochs" in lines[0]


def test_mlflow_paths_derive_from_data_dir(tmp_path):
    cfg = load_config(overrides=[f'pipeline.data_dir="{tmp_path}"'])
    assert cfg.mlflow.tracking_uri == f"sqlite:///{tmp_path}/mlflow.db"
    assert cfg.mlflow.artifact_root == f"{tmp_path}/mlartifacts"


def test_set_mlflow_tracking_uri_reaches_the_registry(tmp_path):
    from lucid_core.surrogate.registry import champion_version, tracking

    db = tmp_path / "store" / "m.db"
    cfg = load_config(overrides=[f'mlflow.tracking_uri="sqlite:///{db}"', f'pipeline.data_dir="{tmp_path / "d"}"'])
    with tracking(cfg.mlflow) as client:
        assert client.tracking_uri == f"sqlite:///{db}"
    assert champion_version(cfg.mlflow) is None  # an empty store: no champion, no crash
    assert db.is_file()  # the store the override named, not <data_dir>/mlflow.db
    assert not (tmp_path / "d" / "mlflow.db").exists()
