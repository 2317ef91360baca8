#!/usr/bin/env bash
# agglo set-up: installs what is missing, builds the LIGGGHTS plugin and the
# launcher, creates the Python environment, then runs the main job.
#
#   ./setup.sh            set up everything and run the main job
#   ./setup.sh --no-run   set up only (used by ./test.sh)
#
# Idempotent; works as root or through sudo.  Debian 12 / Ubuntu 22.04+.
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
RUN_MAIN=1
[[ "${1:-}" == "--no-run" ]] && RUN_MAIN=0

APT_PACKAGES=(liggghts libliggghts-dev liggghts-doc libopenmpi-dev openmpi-bin yade python3-yade
              cmake g++ make python3-venv python3-pip
              # Debian's Snakemake 7.21 and the libraries the workflow needs with it
              # (the .venv has Snakemake 9 from PyPI; both are supported and tested)
              snakemake python3-pandas python3-scipy python3-matplotlib python3-tqdm python3-yaml
              # OVITO's off-screen renderer (the pictures) needs a Vulkan driver: Mesa's software one
              libvulkan1 mesa-vulkan-drivers
              # a one-node SLURM for the test of the cluster profiles (tests/test_slurm.py)
              slurm-wlm munge)

say() { printf '\n== agglo setup: %s\n' "$*"; }

# ---- Debian packages ----------------------------------------------------
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  say "installing Debian packages: ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    SUDO="sudo"
  fi
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  say "Debian packages present"
fi

# ---- plugin and launcher ------------------------------------------------
say "building the LIGGGHTS plugin (build/)"
cmake -S liggghts_plugins -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"

# ---- Python environment -------------------------------------------------
# Debian's interpreter (the one YADE uses), not whatever python3 is first on PATH
PY=/usr/bin/python3
if [[ ! -x .venv/bin/python ]]; then
  say "creating the virtual environment .venv"
  "$PY" -m venv .venv
fi
stamp=.venv/.agglo-installed
if [[ ! -f $stamp || pyproject.toml -nt $stamp ]]; then
  say "installing the agglo Python package and its PyPI dependencies"
  .venv/bin/python -m pip install -q --upgrade pip
  .venv/bin/python -m pip install -q -e ".[test,workflow,render]"
  touch "$stamp"
fi
ln -sf "$ROOT/build/liggghts-agglo" .venv/bin/liggghts-agglo

if ((RUN_MAIN)); then
  say "main job"
  .venv/bin/python -m agglo main-job
fi
say "done (activate with: source .venv/bin/activate)"
