# Only for --use-conda/--sdm conda users: agglo normally runs in the
# project's .venv (./setup.sh), with LIGGGHTS from Debian's packages.
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - numpy
  - pandas
  - scipy
  - matplotlib
  - pyyaml
  - tqdm
  - pip
  - pip:
      - ovito>=3.10
