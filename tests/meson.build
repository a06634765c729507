# One subdir per area; each appends its own tests.
foreach area : ['core', 'raster', 'text', 'textlayer', 'display', 'input', 'lab', 'examples', 'lab-extras', 'imageio', 'qemu', 'bench', 'fuzz', 'docs', 'term', 'compat', 'install', 'debian']
  if import('fs').exists(area / 'meson.build')
    subdir(area)
  endif
endforeach
