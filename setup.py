"""pyproject.toml's setuptools backend driving CMake: the extension toptrace._toptrace is the
CMake target toptrace_python (python/CMakeLists.txt), built in build-pip/ (a Release unity build
of the layers and the module only, with ccache when it is installed), then copied where
setuptools packs it. TOPTRACE_PIP_BUILD_DIR picks another folder, TOPTRACE_PIP_JOBS the jobs
(default 2)."""
import os
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class BuildWithCMake(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("TOPTRACE_PIP_BUILD_DIR", os.path.join(ROOT, "build-pip"))
        configure = ["cmake", "-S", ROOT, "-B", build]
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            configure += ["-DCMAKE_BUILD_TYPE=Release", "-DTOPTRACE_UNITY_BUILD=ON",
                          "-DTOPTRACE_BUILD_TESTS=OFF", "-DTOPTRACE_BUILD_BENCH=OFF"]
            if shutil.which("ninja"):
                configure += ["-G", "Ninja"]
            if shutil.which("ccache"):
                configure += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
        configure += ["-DTOPTRACE_BUILD_PYTHON=ON", "-DPython3_EXECUTABLE=" + sys.executable]
        subprocess.run(configure, check=True)
        jobs = os.environ.get("TOPTRACE_PIP_JOBS", "2")
        subprocess.run(["cmake", "--build", build, "-j", jobs, "--target", "toptrace_python"],
                       check=True)
        name = "_toptrace" + sysconfig.get_config_var("EXT_SUFFIX")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(build, "python", "toptrace", name), target)


os.makedirs(os.path.join(ROOT, "build-pip"), exist_ok=True)  # egg_base
setup(ext_modules=[CMakeExtension("toptrace._toptrace")],
      cmdclass={"build_ext": BuildWithCMake},
      options={"build": {"build_base": os.path.join("build-pip", "setuptools")},
               "egg_info": {"egg_base": "build-pip"}})
