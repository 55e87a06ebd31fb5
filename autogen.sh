#!/bin/sh
# Regenerate the autotools build files (configure, Makefile.in); they are not kept in git.
set -e
cd "$(dirname "$0")"
autoreconf --install --force
