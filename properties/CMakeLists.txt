# properties: see the README in this folder.
