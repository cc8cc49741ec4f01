"""Builds the wheel's extension with the project's CMake build (see pyproject.toml).

The extension grasp._grasp is the CMake target grasp_python; it is built in
$GRASP_BUILD_DIR (default build/, configured here if it is not yet) and copied into
the wheel with the pure-Python files of python/grasp/.
"""

import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.path.abspath(os.environ.get("GRASP_BUILD_DIR", os.path.join(ROOT, "build")))
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build_dir,
                                   "-DCMAKE_BUILD_TYPE=Release",
                                   "-DPython_EXECUTABLE=" + sys.executable])
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "grasp_python",
                               "-j", str(os.cpu_count() or 1)])
        built = glob.glob(os.path.join(build_dir, "python", "grasp", "_grasp*.so"))
        if len(built) != 1:
            sys.exit("setup.py: expected one _grasp*.so in %s/python/grasp, found %d"
                     % (build_dir, len(built)))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    packages=["grasp"],
    package_dir={"": "python"},
    package_data={"grasp": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("grasp._grasp", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": os.path.join("build", "setuptools")},
             "egg_info": {"egg_base": os.path.join("build", "setuptools")}},
    zip_safe=False,
)
