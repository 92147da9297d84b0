"""scripts/clang_tidy_cached.py, the clang-tidy driver of scripts/lint.sh (issue 25): a unit with a diagnostic fails
and is never cached; once clean it is skipped while its sources are unchanged; a change to a project header it
includes (or to .clang-tidy) analyses it again. A real clang-tidy on a real one-file project in a temporary folder."""
import json
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TIDY = shutil.which("clang-tidy-14") or shutil.which("clang-tidy")
pytestmark = pytest.mark.skipif(TIDY is None, reason="no clang-tidy")

# A type with a copy constructor of its own, expensive to copy for performance-unnecessary-value-param, and no standard
# header to parse: clang-tidy takes 0.2 s on the unit (with std::string and <string>, 4 s; this file's tests 35 s in CI).
HEAVY = "struct Heavy {\n  Heavy(const Heavy& other);\n  std::size_t n;\n};\n"
COPIED = "std::size_t probe(Heavy h) { return h.n + kExtra; }\n"  # performance-unnecessary-value-param
CLEAN = "std::size_t probe(const Heavy& h) { return h.n + kExtra; }\n"


def project(tmp_path, body):
    (tmp_path / "src").mkdir(exist_ok=True)
    (tmp_path / "include").mkdir(exist_ok=True)
    shutil.copy(ROOT / ".clang-tidy", tmp_path / ".clang-tidy")
    header = tmp_path / "include" / "extra.hpp"
    if not header.exists():
        header.write_text("#pragma once\n#include <cstddef>\ninline constexpr std::size_t kExtra = 1;\n")
    (tmp_path / "src" / "probe.cpp").write_text('#include "extra.hpp"\n' + HEAVY + body)
    unit = tmp_path / "src" / "probe.cpp"
    db = tmp_path / "db"
    db.mkdir(exist_ok=True)
    (db / "compile_commands.json").write_text(json.dumps([{
        "directory": str(tmp_path), "file": str(unit),
        "command": f"/usr/bin/c++ -std=c++20 -I{tmp_path / 'include'} -c {unit}"}]))


def lint(tmp_path, *extra):
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "clang_tidy_cached.py"), "--tidy", TIDY,
                        "-p", "db", "--files", "/src/", "--cache", "cache", "--log", "tidy.log", "--jobs", "2",
                        *extra],
                       cwd=tmp_path, capture_output=True, text=True, timeout=600)
    return r.returncode, r.stderr


def test_failures_are_not_cached_and_clean_units_are_skipped_until_a_source_changes(tmp_path):
    project(tmp_path, COPIED)
    code, err = lint(tmp_path)
    assert code == 1 and "performance-unnecessary-value-param" in err and "probe.cpp:6:" in err, err
    code, err = lint(tmp_path)
    assert code == 1 and "1 with diagnostics" in err, err  # reported again: a failure is never cached

    project(tmp_path, CLEAN)
    code, err = lint(tmp_path)
    assert code == 0 and "1 analysed clean" in err, err
    code, err = lint(tmp_path)
    assert code == 0 and "1 unchanged since a clean run" in err, err

    (tmp_path / "include" / "extra.hpp").write_text(
        "#pragma once\n#include <cstddef>\ninline constexpr std::size_t kExtra = 2;\n")
    code, err = lint(tmp_path)
    assert code == 0 and "1 analysed clean" in err, err  # a header it includes changed: analysed again

    with open(tmp_path / ".clang-tidy", "a") as f:
        f.write("# changed\n")
    code, err = lint(tmp_path)
    assert code == 0 and "1 analysed clean" in err, err


def test_a_committed_list_of_clean_keys_serves_a_checkout_elsewhere_until_a_source_changes(tmp_path):
    first, second = tmp_path / "first", tmp_path / "elsewhere"
    first.mkdir()
    project(first, COPIED)
    code, err = lint(first, "--write-known-clean", "clean.keys")
    assert code == 1 and not (first / "clean.keys").exists(), err  # written only when every unit is clean
    project(first, CLEAN)
    code, err = lint(first, "--write-known-clean", "clean.keys")
    assert code == 0 and "1 clean keys written" in err, err

    # The same sources in another folder (CI's clone), no cache: the list stands for it.
    second.mkdir()
    project(second, CLEAN)
    shutil.copy(first / "clean.keys", second / "clean.keys")
    code, err = lint(second, "--known-clean", "clean.keys")
    assert code == 0 and "1 unchanged since a clean run" in err, err
    # A changed unit is analysed (and its diagnostic reported) whatever the list says.
    project(second, COPIED)
    shutil.rmtree(second / "cache")
    code, err = lint(second, "--known-clean", "clean.keys")
    assert code == 1 and "performance-unnecessary-value-param" in err, err
