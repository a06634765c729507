# Tests on a real kernel: Debian's kernel under qemu-system-x86_64 (TCG) with
# a busybox initramfs holding bgiprobe, linked statically. run.py skips (77)
# when qemu, busybox or the kernel package cannot be had.
qemu_opt = get_option('qemu_tests')
# Static guest programs cannot link the sanitizer runtimes: no qemu tests in sanitizer builds.
# The guest is the host machine: x86_64 (qemu-system-x86_64 pc), or aarch64
# (the cross build of .ci/cross/aarch64.txt, on qemu-system-aarch64 virt).
qemu_configs = {'x86_64' : ['bochs', 'bochs800', 'virtio', 'vesa32', 'vesa24', 'vesa16'],
                'aarch64' : ['arm64']}
if not qemu_opt.disabled() and host_machine.cpu_family() in qemu_configs and host_machine.system() == 'linux' and get_option('b_sanitize') == 'none'
  # A fully static guest program: the static library and the static forms
  # of its dependencies (Debian ships libdrm.a, libevdev.a, libpng16.a, libz.a).
  probe_deps = [dependency('libpng', static : true), dependency('threads'),
                cc.find_library('m', static : true)]
  if drm_dep.found()
    probe_deps += dependency('libdrm', static : true)
  endif
  if evdev_dep.found()
    probe_deps += dependency('libevdev', static : true)
  endif
  if chafa_dep.found()
    probe_deps += dependency('chafa', static : true)
  endif
  bgiprobe = executable('bgiprobe', 'bgiprobe.c', 'conioscene.c',
    include_directories : [internal_inc, config_inc, public_inc],
    objects : libbarebgi_static.extract_all_objects(recursive : true),
    dependencies : probe_deps,
    link_args : ['-static'])
  # A lab-style program using only graphics.h, as users write them.
  labdemo = executable('labdemo', 'labdemo.c',
    include_directories : [public_inc],
    objects : libbarebgi_static.extract_all_objects(recursive : true),
    dependencies : probe_deps,
    link_args : ['-static'])
  # bgilab itself (its kiosk runs on the console), from liblab's objects.
  bgilab_static = executable('bgilab-static', bgilab_sources,
    c_args : bgilab_c_args,
    include_directories : [lab_inc, public_inc],
    objects : [libbarebgi_static.extract_all_objects(recursive : true),
               liblab.extract_all_objects(recursive : true)],
    dependencies : probe_deps,
    link_args : ['-static'])
  # the conio scene on the memory backend against Turbo C's cells (fast)
  test('conio-memory', find_program('conio_memory.py'), args : [bgiprobe],
    suite : 'textlayer', timeout : 60)
  qemu_runner = find_program('run.py')
  foreach cfg : qemu_configs[host_machine.cpu_family()]
    test('qemu-' + cfg, qemu_runner,
      args : ['--config', cfg, '--probe', bgiprobe, '--lab', labdemo, '--bgilab', bgilab_static,
              '--guest-script', files('guest.sh'),
              '--fetch', files('fetch-kernel.sh'), '--out', meson.current_build_dir() / ('out-' + cfg)],
      # generous: TCG on a shared, loaded machine runs bochs' 230 checks in 100 s to 500 s
      suite : 'qemu', timeout : 900)
  endforeach
endif
