# The Debian packages and the kiosk booted from them (suite 'debian': slow,
# so not in the default run; .ci/run runs it once: meson test --suite debian).
# `meson test` leaves the suite out; `meson test --setup all --suite debian` runs it.
add_test_setup('quick', exclude_suites : ['debian'], is_default : true)
add_test_setup('all')
# Both need root (mmdebstrap's root mode) and skip (77) without it. They
# share one package build (debs/) and one mmdebstrap system (base/): the
# first to need either makes it, the other waits for it and reuses it.
debs_dir = meson.current_build_dir() / 'debs'
base_dir = meson.current_build_dir() / 'base'
test('debian-package', find_program('test_package.sh'),
  args : [meson.project_source_root(), debs_dir, base_dir],
  suite : 'debian', timeout : 1800, priority : 10, is_parallel : false)
if host_machine.cpu_family() == 'x86_64'
  test('debian-kiosk-boot', find_program('kiosk_boot.py'),
    args : ['--src', meson.project_source_root(), '--debs', debs_dir,
            '--build-debs', files('build-debs.sh'), '--base', base_dir, '--base-sh', files('base.sh'),
            '--in-root', files('in-root.sh'), '--bgilab', bgilab.full_path(),
            '--fetch', files('../qemu/fetch-kernel.sh'), '--out', meson.current_build_dir() / 'boot'],
    depends : bgilab, suite : 'debian', timeout : 2400, is_parallel : false)
endif
