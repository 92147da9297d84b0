"""The Slurm array template (tools/slurm_sweep.sbatch) run with a fake
SLURM_ARRAY_TASK_ID loop, then sweep-merge: equal to the unsharded sweep; the
merge refuses a missing shard."""

import os
import subprocess

from conftest import CLI
from test_sweep import SPEC, read_rows


def test_slurm_array_template_then_merge(tmp_path, cli, source_dir):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC)
    assert cli("sweep", spec, "--jobs", "2", "--quiet", "--out", tmp_path / "whole").returncode == 0
    script = source_dir / "tools" / "slurm_sweep.sbatch"
    n = 3
    for k in range(1, n + 1):
        env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(k), SLURM_ARRAY_TASK_COUNT=str(n), SLURM_ARRAY_TASK_MIN="1",
                   SLURM_CPUS_PER_TASK="1", EHAGP=str(CLI))
        p = subprocess.run(["bash", str(script), str(spec), str(tmp_path / "out")], env=env, capture_output=True,
                           text=True)
        assert p.returncode == 0, p.stderr
    shards = [tmp_path / "out" / f"shard-{k}" for k in range(1, n + 1)]
    p = cli("sweep-merge", tmp_path / "merged", *shards)
    assert p.returncode == 0, p.stderr
    assert read_rows(tmp_path / "merged" / "runs.csv") == read_rows(tmp_path / "whole" / "runs.csv")

    p = cli("sweep-merge", tmp_path / "partial", shards[0], shards[2])
    assert p.returncode == 2 and "shard(s) 2/3 missing" in p.stderr


def test_template_outside_slurm_says_so(tmp_path, source_dir):
    env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
    p = subprocess.run(["bash", str(source_dir / "tools" / "slurm_sweep.sbatch"), "a.toml", str(tmp_path)], env=env,
                       capture_output=True, text=True)
    assert p.returncode != 0 and "not in a Slurm array job" in p.stderr
