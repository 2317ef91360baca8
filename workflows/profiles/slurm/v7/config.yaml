# Snakemake 7.x (Debian's 7.21) on SLURM:
#   snakemake --profile workflows/profiles/slurm/v7 --configfile workflows/config/paper_impact.yaml
# Each LIGGGHTS run asks for as many tasks as the config's engine.mpi_ranks
# (the rule's threads) and the config's timeout (the rule's runtime, minutes).
cluster: >-
  mkdir -p results/logs/slurm &&
  sbatch --parsable --job-name=agglo-{rule} --ntasks={threads} --cpus-per-task=1
  --time={resources.runtime} --mem-per-cpu={resources.mem_mb_per_cpu}
  --output=results/logs/slurm/{rule}-%j.out
cluster-cancel: scancel
jobs: 200
default-resources:
  - mem_mb_per_cpu=2000
  - runtime=60
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
