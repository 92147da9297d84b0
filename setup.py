"""The Python package ehagp for pip: `pip install --no-build-isolation .` in a venv
made with `/usr/bin/python3 -m venv --system-site-packages` (docs/python.md).

The extension _ehagp is the one CMake builds (python/CMakeLists.txt) in the release
build folder (build/release, or $EHAGP_BUILD_DIR): configured with the release
preset if it is not yet, then `cmake --build --target _ehagp` (a no-op when it is up
to date), and copied into the wheel beside python/ehagp/*.py. Only Debian's
/usr/bin/python3, or a venv of it, can use that module: the build refuses others.
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
DEBIAN_PYTHON = "/usr/bin/python3"


def version() -> str:
    m = re.search(r"project\(ehagp VERSION (\S+)", (ROOT / "CMakeLists.txt").read_text())
    return m.group(1)


def check_interpreter():
    if os.path.realpath(sys.executable) != os.path.realpath(DEBIAN_PYTHON) and \
            os.path.realpath(os.path.join(sys.base_prefix, "bin", "python3")) != os.path.realpath(DEBIAN_PYTHON):
        sys.exit(f"ehagp: the module is built for Debian's {DEBIAN_PYTHON} (its NumPy and pybind11), "
                 f"not {sys.executable} (Python {sys.version.split()[0]}): install into a venv made with "
                 f"`{DEBIAN_PYTHON} -m venv --system-site-packages VENV`")


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = pathlib.Path(os.environ.get("EHAGP_BUILD_DIR", ROOT / "build" / "release"))
        if not (build_dir / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "--preset", "release"], cwd=ROOT, check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_ehagp", "-j2"], cwd=ROOT, check=True)
        built = sorted((build_dir / "python" / "ehagp").glob("_ehagp*.so"))
        if len(built) != 1:
            sys.exit(f"ehagp: expected one _ehagp*.so in {build_dir / 'python' / 'ehagp'}, found {len(built)}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], target)


check_interpreter()  # first: pip's metadata step already runs this file
setup(
    name="ehagp",
    version=version(),
    description="Sliding-mode control of an electrohydraulic actuator with online GP compensation",
    packages=["ehagp"],
    package_dir={"ehagp": "python/ehagp"},
    package_data={"ehagp": ["*.pyi", "py.typed"]},
    ext_modules=[Extension("ehagp._ehagp", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    python_requires=">=3.11",
    # setuptools' own folders under build/ (make clean removes them), not in the source tree
    options={"build": {"build_base": "build/setuptools"}, "egg_info": {"egg_base": "build"}},
    zip_safe=False,
)
