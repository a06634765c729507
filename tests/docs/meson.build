# Documentation kept true: every environment variable the library reads is in
# the README's table (and every row of it is read).
test('env-documented', find_program('env_documented.py'),
  args : [meson.project_source_root(), meson.project_source_root() / 'README.md'],
  suite : 'docs')
