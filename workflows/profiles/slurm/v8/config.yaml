# Snakemake 8 and later on SLURM (needs the executor plugin:
#   pip install snakemake-executor-plugin-slurm):
#   snakemake --profile workflows/profiles/slurm/v8 --configfile workflows/config/paper_impact.yaml
# Set your partition/account below or with --default-resources.
executor: slurm
jobs: 200
default-resources:
  mem_mb_per_cpu: 2000
  runtime: 60
  # slurm_partition: compute
  # slurm_account: myproject
set-resources:
  impact_run:
    # one MPI task per rank; the rule's threads are engine.mpi_ranks
    tasks: 1
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
