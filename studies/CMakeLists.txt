# studies: see the README in this folder.
