# HRC experiments of Chapters 5-6: the synthetic cohort (default) and per-participant measures.


if SYNTHETIC_HRC:

    rule synthetic_hrc:
        input:
            targets=TARGETS,
            orders=[CAR_ORDERS] if CAR_ORDERS else [],
        output:
            characters=CALIBRATED_CHARACTERS,
            questionnaire=CALIBRATED_QUESTIONNAIRE,
        params:
            seed=SEED,
            n=config["synthetic"]["hrc"]["n_participants"],
            rho=config["synthetic"]["hrc"]["within_subject_correlation"],
            orders=f"--orders {CAR_ORDERS}" if CAR_ORDERS else "",
            code=code("synthesise_hrc"),
        group:
            "inputs"
        conda:
            ENV
        log:
            "logs/synthetic_hrc.log",
        shell:
            "python -m pipeline synthesise-hrc --targets {input.targets} {params.orders}"
            " --seed {params.seed} --n-participants {params.n} --correlation {params.rho}"
            " --characters {output.characters} --questionnaire {output.questionnaire} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


if config["input"]["interviews"] == "synthetic":

    rule synthetic_interviews:
        input:
            targets=config["synthetic"]["hrc"]["targets"],
        output:
            INTERVIEWS,
        params:
            seed=SEED,
            n=config["synthetic"]["hrc"]["n_participants"],
            agreement=config["synthetic"]["interviews"]["agreement"],
            code=code("synthesise_interviews"),
        group:
            "inputs"
        conda:
            ENV
        log:
            "logs/synthetic_interviews.log",
        shell:
            "python -m pipeline synthesise-interviews --targets {input.targets} --seed {params.seed}"
            " --n-participants {params.n} --agreement {params.agreement} --out {output} 3>&2 2> {log} || (cat {log} >&2; exit 1)"


rule hrc_measures:
    input:
        characters=VALIDATED_HRC["characters"],
        questionnaire=VALIDATED_HRC["questionnaire"],
    output:
        measures="results/hrc/participant_measures.csv",
        car="results/hrc/car_trials.csv",
    params:
        inputs=HRC_DIGEST,
        code=code("measure"),
    group:
        "hrc_inputs"
    conda:
        ENV
    log:
        "logs/hrc_measures.log",
    shell:
        "python -m pipeline measures --characters {input.characters} --questionnaire {input.questionnaire}"
        " --out {output.measures} --car-out {output.car} 3>&2 2> {log} || (cat {log} >&2; exit 1)"
