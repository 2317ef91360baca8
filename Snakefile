# agglo: parameter sweeps of the agglomerate scenes, their analysis and the
# master curves.  Main job:  snakemake --cores all
#   (config: workflows/config/default.yaml; another: --configfile FILE)
# Report:                    snakemake --report results/report.html
# Cluster:                   see docs/workflow.md (profiles in workflows/profiles/slurm)

from snakemake.utils import min_version

min_version("7.21")


# the default sweep unless a config is given (--configfile), which replaces
# it rather than being merged into it
if not config:

    configfile: "workflows/config/default.yaml"


include: "workflows/rules/common.smk"
include: "workflows/rules/impact.smk"
include: "workflows/rules/erosion.smk"
include: "workflows/rules/shear_fragmentation.smk"
include: "workflows/rules/runs.smk"
include: "workflows/rules/pictures.smk"


rule all:
    input:
        scene_targets(),
    default_target: True


onerror:
    # the points that failed, each with the reason from its log
    from agglo.workflow import failed_points, format_failed_points

    print(format_failed_points(failed_points(RESULTS)) or "no run failed (see Snakemake's log above)")
