# reports: see the README in this folder.
