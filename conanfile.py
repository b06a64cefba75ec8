"""Conan 2 recipe for dualq, a header-only library: one package for every configuration.

    conan create .            # exports, packages include/ and runs test_package/
    # in a consumer's conanfile.txt:  [requires] dualq/<version>  (see README "Use it from")

The version is read from VERSION, like CMakeLists.txt and meson.build. The package declares no
settings, so its package id is the same for every compiler, build type and architecture.
"""
import os

from conan import ConanFile
from conan.tools.files import copy, load
from conan.tools.layout import basic_layout


class DualqConan(ConanFile):
    name = "dualq"
    description = ("Header-only C++17 dual quaternions and their Clifford algebras "
                   "(Goldman 2024)")
    topics = ("dual-quaternions", "quaternions", "clifford-algebra", "geometry", "header-only")
    package_type = "header-library"
    exports_sources = "include/dualq/*", "VERSION"
    no_copy_source = True

    def set_version(self):
        self.version = load(self, os.path.join(self.recipe_folder, "VERSION")).strip()

    def layout(self):
        basic_layout(self)

    def package(self):
        copy(self, "*", os.path.join(self.source_folder, "include", "dualq"),
             os.path.join(self.package_folder, "include", "dualq"))

    def package_info(self):
        # Header-only: no libraries, no binaries. CMakeDeps and PkgConfigDeps give the same
        # names as dualq's own CMake package and dualq.pc.
        self.cpp_info.bindirs = []
        self.cpp_info.libdirs = []
        self.cpp_info.set_property("cmake_file_name", "dualq")
        self.cpp_info.set_property("cmake_target_name", "dualq::dualq")
        self.cpp_info.set_property("pkg_config_name", "dualq")
