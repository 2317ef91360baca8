# Pictures of the particles: for every scene, the before/after images of a
# few of its runs (each run writes particles.png and VTK files for ParaView
# into its folder) in one figure for the report and results/figures/.

PICTURE_SCENES = [s for s in REGISTRY if scene_enabled(s)]

if PICTURE_SCENES:

    rule pictures:
        input:
            # after every run of the scene (its collected table)
            f"{RESULTS}/{{scene}}/summary.csv",
        output:
            report(f"{RESULTS}/figures/{{scene}}_particles.png", category="pictures of the particles"),
        log:
            f"{RESULTS}/logs/pictures_{{scene}}.log",
        wildcard_constraints:
            scene="|".join(PICTURE_SCENES),
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/pictures.py"
