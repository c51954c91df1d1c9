# Closed-loop HRC sessions (Chapters 5-6): the fitted architecture as the robot; the sessions as
# an HRC input (input.hrc: closed_loop) and their own exhibits (in every run).
CLOSED_LOOP_FITS = {
    "policy": "results/chapter4/colour_distance/r1/fit.json",
    "layer": "results/chapter4/negotiation_colour_distance/r1/fit.json",
}


CLOSED_LOOP_LABEL = f"closed-loop sessions with the fitted architecture as the robot, seed {SEED}"
# What the simulation reads of closed_loop: not the power settings, which only the power step
# reads, nor the car task's trial orders, an input file of the sessions step alone, nor the
# processes it runs on, which do not change its outputs.
SESSION_SETTINGS = json.dumps(
    {k: v for k, v in config["closed_loop"].items() if k not in ("power", "car_orders", "threads")},
    sort_keys=True,
)


rule calibrate_pace:
    input:
        **CLOSED_LOOP_FITS,
        reported=config["reported"],
    output:
        "results/closed_loop/pace.json",
    threads: config["closed_loop"]["threads"]
    params:
        seed=SEED,
        settings=SESSION_SETTINGS,
        grid=config["chapter4"]["grid_cell_m"],
        substeps=config["chapter4"]["substeps"],
        code=code("closed_loop_pace"),
    conda:
        ENV
    log:
        "logs/calibrate_pace.log",
    shell:
        "python -m pipeline calibrate-pace --settings {params.settings:q} --grid-cell-m {params.grid}"
        " --substeps {params.substeps} --seed {params.seed} --workers {threads} --policy-fit {input.policy}"
        " --layer-fit {input.layer} --reported {input.reported} --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule closed_loop_sessions:
    input:
        **CLOSED_LOOP_FITS,
        pace="results/closed_loop/pace.json",
        car_orders=config["closed_loop"]["car_orders"],
    output:
        characters="results/closed_loop/sessions.csv",
        samples="results/closed_loop/samples.parquet",
        frames="results/closed_loop/frames.pkl",
    threads: config["closed_loop"]["threads"]
    params:
        seed=SEED,
        settings=SESSION_SETTINGS,
        grid=config["chapter4"]["grid_cell_m"],
        substeps=config["chapter4"]["substeps"],
        code=code("closed_loop_sessions"),
    conda:
        ENV
    log:
        "logs/closed_loop_sessions.log",
    shell:
        "python -m pipeline simulate-sessions --settings {params.settings:q} --grid-cell-m {params.grid}"
        " --substeps {params.substeps}"
        " --seed {params.seed} --workers {threads} --policy-fit {input.policy} --layer-fit {input.layer} --pace {input.pace}"
        " --car-orders {input.car_orders} --characters {output.characters} --samples {output.samples} --frames {output.frames} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


if CLOSED_LOOP_HRC:

    rule closed_loop_input:
        input:
            sessions="results/closed_loop/sessions.csv",
        output:
            HRC_CHARACTERS,
        params:
            code=code("closed_loop_input"),
        conda:
            ENV
        log:
            "logs/closed_loop_input.log",
        shell:
            "python -m pipeline closed-loop-input --sessions {input.sessions}"
            " --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule closed_loop_exhibits:
    input:
        sessions="results/closed_loop/sessions.csv",
        frames="results/closed_loop/frames.pkl",
        samples="results/closed_loop/samples.parquet",
        pace="results/closed_loop/pace.json",
        reported=config["reported"],
    output:
        outputs_of(registry.of_rule("closed_loop_exhibits")),
    params:
        registry=helpers.registry_entries(rule="closed_loop_exhibits"),
        alpha=config["analysis"]["alpha"],
        label=CLOSED_LOOP_LABEL,
        code=code("closed_loop_exhibits"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/closed_loop_exhibits.log",
    shell:
        "python -m pipeline closed-loop-exhibits --sessions {input.sessions} --frames {input.frames}"
        " --samples {input.samples} --reported {input.reported} --pace {input.pace} --alpha {params.alpha} --data-label {params.label:q}"
        " --tables-dir reports/tables --figures-dir reports/figures 3>&2 2> {log} || (cat {log} >&2; exit 1)"


# Power and the ROPE sensitivity on two spreads: the sessions' and the HRC input's.
SPREADS_LABEL = f"{CLOSED_LOOP_LABEL}; HRC input: {DATA_LABEL}"


rule closed_loop_power:
    input:
        sessions="results/closed_loop/sessions.csv",
        measures=DATASETS["measures"],
        reported=config["reported"],
    output:
        outputs_of(registry.of_rule("closed_loop_power")),
    params:
        registry=helpers.registry_entries(rule="closed_loop_power"),
        seed=SEED,
        power=json.dumps(config["closed_loop"]["power"], sort_keys=True),
        alpha=config["analysis"]["alpha"],
        label=SPREADS_LABEL,
        code=code("closed_loop_power"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/closed_loop_power.log",
    shell:
        "python -m pipeline closed-loop-power --sessions {input.sessions} --measures {input.measures}"
        " --reported {input.reported} --power {params.power:q} --alpha {params.alpha}"
        " --seed {params.seed} --data-label {params.label:q} --tables-dir reports/tables"
        " 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule rope_sensitivity:
    input:
        sessions="results/closed_loop/sessions.csv",
        measures=DATASETS["measures"],
    output:
        outputs_of(registry.of_rule("rope_sensitivity")),
    params:
        registry=helpers.registry_entries(rule="rope_sensitivity"),
        bayes=json.dumps(registry.for_table(config["bayes"], "5.10"), sort_keys=True),
        label=SPREADS_LABEL,
        code=code("rope_sensitivity"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/rope_sensitivity.log",
    shell:
        "python -m pipeline rope-sensitivity --sessions {input.sessions} --measures {input.measures}"
        " --bayes {params.bayes:q} --data-label {params.label:q} --tables-dir reports/tables"
        " --figures-dir reports/figures 3>&2 2> {log} || (cat {log} >&2; exit 1)"
