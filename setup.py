# Installs the Python package in src/bala through catkin (catkin_python_setup).
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["bala"], package_dir={"": "src"}))
