# A Meson consumer of dualq: the README's form, `dependency('dualq')`, and nothing else.
# tests/consumer/meson/build.sh configures it twice: with dualq as a subproject (a wrap file,
# forced fallback) and with an installed dualq found through pkg-config (no fallback).
project('dualq_consumer_meson', 'cpp',
  default_options: ['cpp_std=c++17', 'warning_level=3', 'werror=true'])

dualq_dep = dependency('dualq')

# The test says which of the two it meant to get, and which version: a subproject is an
# 'internal' dependency, an installed dualq a 'pkgconfig' one.
if dualq_dep.type_name() != get_option('expected_type')
  error('dualq came as a ' + dualq_dep.type_name() + ' dependency, expected ' + get_option('expected_type'))
endif
if dualq_dep.version() != get_option('expected_version')
  error('dualq version ' + dualq_dep.version() + ', expected ' + get_option('expected_version'))
endif

executable('consumer', 'main.cpp', dependencies: dualq_dep)
