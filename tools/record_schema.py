"""The record schemas of ehagp for the tools/ scripts: the fields of metrics.json (and runs.csv's metric columns)
and of log.csv, each with its name, unit, format and how a table shows it. They come from the program itself
(`ehagp schema --json`, run with an argv, no shell) or from the log.schema.json beside a log.csv, so a script never
keeps its own list of fields.

The program is $EHAGP, else build/release/bin/ehagp of this repository.
"""
import json
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent


def cli_path():
    return os.environ.get("EHAGP", str(ROOT / "build" / "release" / "bin" / "ehagp"))


def load(ehagp=None):
    """The whole schema: {"version", "git", "metrics": [...], "provenance": [...], "log": [...]}."""
    out = subprocess.run([ehagp or cli_path(), "schema", "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def by_name(fields):
    """name -> field, in the schema's order."""
    return {f["name"]: f for f in fields}


def head(field):
    """The column head of a table: "label (shown unit)", or the label alone."""
    return field["label"] + (f" ({field['shown_unit']})" if field["shown_unit"] else "")


def shown(field, value):
    """The value as a table shows it: in the shown unit, 4 significant digits; n/a for a missing value."""
    return "n/a" if value is None else f"{field['shown_scale'] * value:.4g}"


def log_fields(log_csv):
    """The columns of a log.csv from the log.schema.json beside it (name -> field), or None without one."""
    sidecar = pathlib.Path(log_csv).with_name("log.schema.json")
    return by_name(json.loads(sidecar.read_text())["fields"]) if sidecar.is_file() else None


def scenario_docs(ehagp=None):
    """section.key -> the doc of every scenario field, from `ehagp config --dump` (lines "key = value  # doc")."""
    out = subprocess.run([ehagp or cli_path(), "config", "--dump"], check=True, capture_output=True, text=True)
    docs, section = {}, ""
    for line in out.stdout.splitlines():
        if line.startswith("["):
            section = line.strip("[] ")
        elif " = " in line and " # " in line:
            docs[f"{section}.{line.split(' = ', 1)[0].strip()}"] = line.split(" # ", 1)[1].strip()
    return docs
