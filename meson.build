# Meson build of dualq, header-only: nothing is compiled, so the project declares no language.
#   * as a subproject (subprojects/dualq.wrap with `[provide] dependency_names = dualq`),
#     `dependency('dualq')` resolves to dualq_dep through meson.override_dependency;
#   * `meson install` installs include/dualq/** and share/pkgconfig/dualq.pc, and then
#     `dependency('dualq')` finds it through pkg-config.
# The version is read from VERSION, like CMakeLists.txt and conanfile.py.
# C++17 is required: a consumer sets cpp_std=c++17 (or later) in its own project().
project('dualq',
  version: files('VERSION'),
  meson_version: '>= 0.63')

subdir('include')  # dualq_headers, installed with their paths

dualq_dep = declare_dependency(include_directories: include_directories('include'))
meson.override_dependency('dualq', dualq_dep)

# The same template as CMake's dualq.pc (cmake/dualq.pc.in). Meson installs to a fixed
# prefix, so the prefix is written out instead of being found from the .pc file.
configure_file(
  input: 'cmake/dualq.pc.in',
  output: 'dualq.pc',
  configuration: {
    'DUALQ_PC_PREFIX': get_option('prefix'),
    'DUALQ_PC_INCLUDEDIR': '${prefix}' / get_option('includedir'),
    'DUALQ_PC_VERSION': meson.project_version(),
  },
  install_dir: get_option('datadir') / 'pkgconfig')
