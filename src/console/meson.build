# files of src/console are appended to lib_sources here
lib_sources += files('console.c', 'restore.c')
