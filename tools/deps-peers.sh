#!/usr/bin/env bash
# Installs the Debian 12 packages of the optional ecosystem peers (make peers, ROT_ECOSYSTEM_PEERS)
# that are missing: tools/deps.sh with its peer package list (properties/peers/README.md).
# Usage: tools/deps-peers.sh [--check]   (--check: only report, never install)
exec "$(dirname "$0")/deps.sh" --peers "$@"
