"""Conan's test of the dualq package: builds tests/consumer/main.cpp (the README's "move a
point" example, which checks its numbers) with find_package(dualq) from CMakeDeps, and runs it."""
import os

from conan import ConanFile
from conan.tools.cmake import CMake, cmake_layout


class DualqTestConan(ConanFile):
    settings = "os", "arch", "compiler", "build_type"
    generators = "CMakeDeps", "CMakeToolchain"

    def requirements(self):
        self.requires(self.tested_reference_str)

    def layout(self):
        cmake_layout(self)

    def build(self):
        cmake = CMake(self)
        cmake.configure()
        cmake.build()

    def test(self):
        # Always run (no can_run() guard): a package test that cannot run must fail, not pass.
        self.run(os.path.join(self.cpp.build.bindir, "consumer"), env="conanrun")
