# Documentation kept true: every environment variable the library reads is in
# the README's table (and every row of it is read).
test('env-documented', find_program('env_documented.py'),
  args : [meson.project_source_root(), meson.project_source_root() / 'README.md'],
  suite : 'docs')
# The rooms' include flow is downward (docs/HACKING.md's floors line).
test('rooms-flow', find_program('rooms_flow.py'), args : [meson.project_source_root()],
  suite : 'docs')
