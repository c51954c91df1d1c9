# Conda environment for `snakemake --software-deployment-method conda` (the README's make
# targets use the project's virtual environment instead). Same pins as requirements.lock.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../requirements.lock
