# Section 4.10: the MLP's hyper-parameter search, seeded MLP and LSTM runs per experiment on
# the DNF's samples and split, then Tables 4.4-4.5 beside the DNF fits.
wildcard_constraints:
    network="mlp|lstm",
    experiment="|".join(MOTION_EXPERIMENTS),


rule ann_search:
    input:
        fit_input=fit_input("individual"),
    output:
        "results/chapter4/ann/mlp_search.json",
    params:
        fit_input=lambda wildcards, input: Path(input.fit_input[0]).parent,
        seed=SEED,
        split=json.dumps(ANN_SPLIT, sort_keys=True),
        ann=json.dumps(ANN_SETTINGS, sort_keys=True),
        inputs=MOTION_DIGEST,
        code=code("ann"),
    conda:
        ENV
    log:
        "logs/ann_search.log",
    shell:
        "python -m pipeline ann-search --fit-input {params.fit_input}"
        " --seed {params.seed} --settings {params.split:q} --ann {params.ann:q}"
        " --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule fit_ann:
    input:
        fit_input=lambda w: fit_input(w.experiment),
        search="results/chapter4/ann/mlp_search.json",
    output:
        "results/chapter4/ann/{network}_{experiment}.json",
    params:
        fit_input=lambda wildcards, input: Path(input.fit_input[0]).parent,
        seed=SEED,
        split=json.dumps(ANN_SPLIT, sort_keys=True),
        ann=json.dumps(ANN_SETTINGS, sort_keys=True),
        inputs=MOTION_DIGEST,
        code=code("ann"),
    conda:
        ENV
    log:
        "logs/fit_ann_{network}_{experiment}.log",
    shell:
        "python -m pipeline fit-ann --network {wildcards.network} --experiment {wildcards.experiment}"
        " --search {input.search} --fit-input {params.fit_input}"
        " --seed {params.seed} --settings {params.split:q} --ann {params.ann:q}"
        " --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule ann_tables:
    input:
        runs=ANN_RUNS,
        search="results/chapter4/ann/mlp_search.json",
        fits=fits_of(INDIVIDUAL_MODELS) + ["results/chapter4/colour/fit.json"],
        layers=fits_of([f"negotiation_{k}" for k in NEGOTIATION_LAYERS]),
        reported=config["reported"],
    output:
        outputs_of(registry.of_rule("ann_tables")),
    params:
        registry=helpers.registry_entries(rule="ann_tables"),
        label=MOTION_LABEL,
        code=code("ann_tables"),
    group:
        "exhibits"
    conda:
        ENV
    log:
        "logs/ann_tables.log",
    shell:
        "python -m pipeline ann-tables --runs {input.runs} --search {input.search}"
        " --fits {input.fits} --layers {input.layers} --reported {input.reported}"
        " --data-label {params.label:q} --tables-dir reports/tables"
        " --comparisons-dir reports/comparison 3>&2 2> {log} || (cat {log} >&2; exit 1)"
