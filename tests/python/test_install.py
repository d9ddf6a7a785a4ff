"""cmake --install puts the package in Python's site directory for the prefix."""

import os
import subprocess
import sys

BUILD = os.environ["SOARSIM_BUILD_DIR"]
SITE = os.environ["SOARSIM_PYTHON_INSTALL_DIR"]


def test_the_installed_package_imports_from_the_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix)],
                   check=True, capture_output=True)
    package = prefix / SITE / "soarsim"
    assert (package / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(prefix / SITE)
    out = subprocess.run([sys.executable, "-c", "import soarsim; print(soarsim.__file__, soarsim.__version__)"],
                         env=env, capture_output=True, text=True, check=True).stdout
    assert out.startswith(str(package))


def test_the_site_directory_is_on_sys_path_for_the_usual_prefixes():
    for prefix in ("/usr/local", "/usr"):
        assert os.path.join(prefix, SITE) in sys.path or not os.path.isdir(prefix), prefix
