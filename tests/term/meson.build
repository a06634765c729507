# The terminal backend (suite 'term'): pure parts, then real terminals
# (tmux; xterm, kitty and mlterm under Xvfb), each skipped (77) only when its tool is absent.
if chafa_dep.found()
  term_scene = executable('term-scene', 'scene.c', dependencies : barebgi_dep,
    include_directories : public_inc)
endif
if chafa_dep.found()
  test('term-unit', executable('test-term-unit', 'test-term-unit.c',
      include_directories : [internal_inc, config_inc], dependencies : barebgi_static_dep),
    suite : 'term')
endif
python3 = find_program('python3', required : false)
if chafa_dep.found() and python3.found()
  test('term-pty', python3, args : [files('ptyterm.py'), term_scene], suite : 'term',
    timeout : 240)
endif
if chafa_dep.found() and python3.found()
  test('term-tmux', python3, args : [files('tmuxterm.py'), term_scene], suite : 'term',
    timeout : 240)
endif
# real X terminals under Xvfb (realterm.py, on xterminal.py): xterm and mlterm
# in sixel, kitty in its graphics protocol, mlterm in iTerm2 images. These and
# the lab and mouse ones run alone (is_parallel false): beside the corpus's
# compiles a second terminal start in one test failed now and then (a clean-clone
# CI run and two reruns: lab-xterm, lab-tmux, mlterm), cause not yet found.
if chafa_dep.found() and python3.found()
  foreach t : ['xterm', 'kitty', 'mlterm', 'mlterm-iterm']
    test('term-' + t, python3, args : [files('realterm.py'), t, term_scene], suite : 'term',
      timeout : 300, is_parallel : false)
  endforeach
  # bgilab's kiosk (two window sizes) and run view, in xterm (sixel) and tmux (symbols)
  foreach where : ['xterm', 'tmux']
    test('term-lab-' + where, python3, args : [files('labterm.py'), bgilab, where],
      suite : 'term', timeout : 600, is_parallel : false)
  endforeach
  # the mouse: xdotool clicks -> the WinBGIm calls, xterm's pixel and mlterm's cell reports
  test('term-mouse', python3, args : [files('mouseterm.py'), term_scene], suite : 'term',
    timeout : 400, is_parallel : false)
endif
