scene: 1
objects:
  # /dev/zero never ends: it must be refused before any importer reads it
  - mesh: /dev/zero
