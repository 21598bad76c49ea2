# Installs the Python package in src/bala (with every subpackage) through catkin (catkin_python_setup).
from setuptools import find_packages, setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=find_packages("src"), package_dir={"": "src"}))
