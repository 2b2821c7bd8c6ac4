# Motion generation (thesis section 4.5): sampled ProMPs in every main-setting AE space and the
# joint space, LSTM-3LR from a random first frame, measured with an action classifier's
# features (aepromp.generation); timing, examples and GIFs.

from aepromp.actions import action_slug
from aepromp.generation import generator_file, generator_keys

GENERATION = "results/generation"
CLASSIFIER = "results/classifier"
GIFS = f"{FIGURES_DIR}/gifs"
_GENERATION_CFG = config["generation"]
#: The main models of the timing's seed (figure 4.18).
GENERATION_TIMING_RUNS = Paramspace(
    runs_of(config["autoencoders"], ["main"], seed=_GENERATION_CFG["timing"]["seed"])
)
#: (model, space) of every generator whose examples become GIFs, in figure order.
GIF_GENERATORS = generator_keys(
    config["autoencoders"]["models"], config["baselines"]["models"]
)


rule train_classifier:
    input:
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        model=f"{CLASSIFIER}/model.pt",
        config=f"{CLASSIFIER}/model.json",
        history=f"{CLASSIFIER}/history.parquet",
    log:
        f"{LOGS}/train_classifier.log",
    benchmark:
        f"{BENCHMARKS}/train_classifier.tsv"
    threads: _GENERATION_CFG["threads"]
    resources:
        **RESOURCES["train"],
    params:
        settings=json.dumps(_GENERATION_CFG["classifier"], sort_keys=True),
        out_dir=lambda wildcards, output: str(Path(output.model).parent),
    shell:
        "aepromp train-classifier --trajectories {input.trajectories} --split {input.split}"
        " --settings {params.settings:q} --threads {threads} --out-dir {params.out_dir}"
        " 2> {log}"


rule generate_ae:
    input:
        unpack(get_lstm3lr),
        model=f"{AE}/{MAIN_RUNS.wildcard_pattern}/model.pt",
        classifier=rules.train_classifier.output.model,
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        quality=f"{GENERATION}/{MAIN_RUNS.wildcard_pattern}/quality.parquet",
        examples=f"{GENERATION}/{MAIN_RUNS.wildcard_pattern}/examples.parquet",
    log:
        f"{LOGS}/generate_ae/{MAIN_RUNS.wildcard_pattern}.log",
    benchmark:
        f"{BENCHMARKS}/generate_ae/{MAIN_RUNS.wildcard_pattern}.tsv"
    threads: _GENERATION_CFG["threads"]
    resources:
        **RESOURCES["small"],
    params:
        run=get_run,
        lstm3lr=lstm3lr_argument,
        settings=generation_settings(),
    shell:
        "aepromp evaluate-generation --model {input.model} --run {params.run:q} {params.lstm3lr}"
        " --classifier {input.classifier} --trajectories {input.trajectories}"
        " --split {input.split} {params.settings} --threads {threads}"
        " --quality {output.quality} --examples {output.examples} 2> {log}"


rule generate_joint:
    input:
        classifier=rules.train_classifier.output.model,
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        quality=f"{GENERATION}/joint/quality.parquet",
        examples=f"{GENERATION}/joint/examples.parquet",
    log:
        f"{LOGS}/generate_joint.log",
    benchmark:
        f"{BENCHMARKS}/generate_joint.tsv"
    threads: _GENERATION_CFG["threads"]
    resources:
        **RESOURCES["small"],
    params:
        source="",
        settings=generation_settings(),
    shell:
        "aepromp evaluate-generation {params.source} --classifier {input.classifier}"
        " --trajectories {input.trajectories} --split {input.split} {params.settings}"
        " --threads {threads} --quality {output.quality} --examples {output.examples} 2> {log}"


use rule generate_joint as generation_real with:
    output:
        quality=f"{GENERATION}/real/quality.parquet",
        examples=f"{GENERATION}/real/examples.parquet",
    log:
        f"{LOGS}/generation_real.log",
    benchmark:
        f"{BENCHMARKS}/generation_real.tsv"
    params:
        source="--real",
        settings=generation_settings(),


rule gather_generation:
    input:
        quality=generation_parts("quality"),
        examples=generation_parts("examples"),
    output:
        quality=f"{TABLES}/generation.parquet",
        examples=f"{TABLES}/generation_examples.parquet",
    log:
        f"{LOGS}/gather_generation.log",
    resources:
        **RESOURCES["small"],
    shell:
        "aepromp gather-generation --quality {input.quality} --examples {input.examples}"
        " --out {output.quality} --out-examples {output.examples} 2> {log}"


rule time_generation:
    input:
        models=[model for model, _ in timed_generators()],
        baselines=[b for _, b in timed_generators() if b != "-"],
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        f"{TABLES}/generation_timing.parquet",
    log:
        f"{LOGS}/time_generation.log",
    benchmark:
        f"{BENCHMARKS}/time_generation.tsv"
    threads: 1  # the timing's own: medians of one-thread generations
    resources:
        **RESOURCES["small"],
    params:
        generators=" ".join(f"--generator {m} {b}" for m, b in timed_generators()),
        settings=generation_settings(),
    shell:
        "aepromp time-generation {params.generators} --trajectories {input.trajectories}"
        " --split {input.split} {params.settings} --threads {threads} --out {output} 2> {log}"


rule generation_gifs:
    input:
        rules.gather_generation.output.examples,
    output:
        [
            report(
                f"{GIFS}/{{slug}}/{generator_file(*key)}.gif",
                caption="../report/generation_gif.rst",
                category="4.5 Motion generation",
                subcategory="{slug}",
            )
            for key in GIF_GENERATORS
        ],
    log:
        f"{LOGS}/generation_gifs/{{slug}}.log",
    resources:
        **RESOURCES["small"],
    params:
        action=lambda wildcards: {
            action_slug(a): a for a in config["data"]["actions"]
        }[wildcards.slug],
        seed=_GENERATION_CFG["examples_seed"],
        dpi=_GENERATION_CFG["gif_dpi"],
        out_dir=lambda wildcards: f"{GIFS}/{wildcards.slug}",
    shell:
        "aepromp generation-gifs --examples {input} --action {params.action}"
        " --seed {params.seed} --dpi {params.dpi} --out-dir {params.out_dir} 2> {log}"
