from setuptools import setup, Extension
from Cython.Build import cythonize
import pybind11
flags=["-O2","-std=c++17","-ffp-contract=off"]
setup(ext_modules=cythonize([Extension("cy",["cy.pyx"],language="c++",extra_compile_args=flags)])+[Extension("pb",["pb.cpp"],include_dirs=[pybind11.get_include()],language="c++",extra_compile_args=flags)])
