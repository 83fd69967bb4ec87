#!/usr/bin/env bash
# Installs the Debian packages named on the command line that are not installed yet (apt-get
# update first; sudo when not root). Used by setup.sh and sanitize.sh; a no-op when
# PLIANT_SKIP_APT=1 or when everything is present.
#   scripts/install_packages.sh TAG PACKAGE...     (TAG prefixes the progress line)
set -euo pipefail
tag="$1"
shift
[[ "${PLIANT_SKIP_APT:-0}" == 1 ]] && exit 0
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]})) || exit 0
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
echo "$tag: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
