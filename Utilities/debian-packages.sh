# Debian packages for the Utilities/ scripts (sourced, not run): the check and the install that
# setup.sh, fuzz.sh and device-check.sh share.

# missing_debian_packages PACKAGE...: prints, space-separated, those that are not installed.
missing_debian_packages() {
  local p missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  echo "${missing[*]}"
}

# install_debian_packages PACKAGE...: installs (apt-get, through sudo unless root) those that are
# not installed yet; nothing (no apt-get update) when all are there.
install_debian_packages() {
  local missing sudo_cmd=""
  read -r -a missing <<< "$(missing_debian_packages "$@")"
  [ ${#missing[@]} -gt 0 ] || return 0
  echo "== installing Debian packages: ${missing[*]}"
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
}
