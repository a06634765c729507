# libFuzzer targets (README.md here). Adding one is two lines: its source
# in fuzz_targets below and its seeds in corpus/NAME/ (at least one file).
# A target that needs more than the library adds its dependencies to
# fuzz_target_deps.
fuzz_targets = {
  'jhf' : files('fuzz_jhf.c'),
  'script' : files('fuzz_script.c'),
  'api' : files('fuzz_api.c'),
  'chr' : files('fuzz_chr.c'),
  'image' : files('fuzz_image.c'),
  'check-stdin' : files('fuzz_check_stdin.c', '../../src/app/check_spec.c', '../../src/app/check_ref.c'),
  'kiosk_conf' : files('fuzz_kiosk_conf.c') + kiosk_conf_src,
  'termesc' : files('fuzz_termesc.c'),
}
fuzz_target_deps = {
  # bgilab check's --stdin templates: the lab's modules, bgilab's check_spec.c
  'check-stdin' : [declare_dependency(link_with : liblab,
                                      include_directories : [lab_inc, include_directories('../../src/app')])],
  'kiosk_conf' : [declare_dependency(link_with : liblab, include_directories : [lab_inc, app_inc])],
}
# the terminal backend's reply parser (built with libchafa only)
if chafa_dep.found()
  fuzz_targets += {'termreply' : files('fuzz_termreply.c')}
endif
# seeds outside the repo (read only), e.g. the installed fonts
fuzz_seed_dirs = {'jhf' : [get_option('hershey_dir')]}

fuzz_inc = [config_inc, internal_inc, public_inc]
fuzz_env = ['BGI_FONTDIR=' + get_option('hershey_dir'), 'BGI_BACKEND=memory']
fuzz_runner = find_program('run-target.sh')
foreach name, src : fuzz_targets
  corpus = meson.current_source_dir() / 'corpus' / name
  deps = [barebgi_static_dep] + fuzz_target_deps.get(name, [])
  if get_option('fuzz').enabled()
    # the clang build of tests/fuzz/run.sh: libFuzzer drives the target
    exe = executable('fuzz-' + name, src,
      include_directories : fuzz_inc,
      dependencies : deps,
      c_args : ['-fsanitize=fuzzer'],
      link_args : ['-fsanitize=fuzzer'])
    # BGI_FUZZ_SECONDS (default 60) bounds each run; any finding fails it.
    # One libFuzzer process each: run.sh runs two at a time on 2 cores.
    test('fuzz-' + name, fuzz_runner, args : [exe, corpus] + fuzz_seed_dirs.get(name, []),
      env : fuzz_env, suite : 'fuzz', timeout : 0)
  else
    # every build: the seeds (and findings kept as seeds) replayed once
    exe = executable('fuzz-replay-' + name, src, 'replay.c',
      include_directories : fuzz_inc,
      dependencies : deps)
    test('fuzz-replay-' + name, exe, args : [corpus],
      env : fuzz_env, suite : 'fuzz-replay', timeout : 60)
  endif
endforeach
