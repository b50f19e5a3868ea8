# Tolerances of `repro compare-tables`: every printed cell of paper_tables/<table>.csv
# against the same cell of repro/tables/<table>.csv.
#
# Per table: `default` plus `rules` (first match wins); a rule selects `columns` and/or
# `rows` (omitted = all). Every tolerance says where it comes from (`justification`).
# Kinds (src/snake_trex/compare.py):
#   exact        |regen - printed| <= half a unit of the printed last digit
#   absolute     |regen - printed| <= atol (+ that half unit); `atol_from` takes atol from
#                a printed cell (times `multiplier`), i.e. from the thesis' own spread
#   relative     |regen - printed| <= rtol * |printed| (+ that half unit)
#   ratio        min_ratio <= regen / printed <= max_ratio
#   statistical  the PRINTED value lies in the central `coverage` interval of NDCG over
#                `n_permutations` random permutations (numpy default_rng(seed)) of N items
#   report_only  shown, never judged
#
# Derived numbers (recomputed by tests/test_paper_tables.py::test_tolerance_derivations):
#   t = t_{0.995, 4} = 4.6041 (99 % two-sided, 5 agents -> 4 degrees of freedom)
#   the printed Std is the population std s0 (ddof=0, see NOTES.md); sample s = s0*sqrt(5/4)
#   mean of 5 vs mean of 5:   t * s * sqrt(2/5) = t * s0 * sqrt(1/2) = 3.2556 * s0
#   one draw vs one draw:     t * s * sqrt(2)   = t * s0 * sqrt(5/2) = 7.2797 * s0
#   std vs std (F test):      F_{0.995}(4, 4) = 23.155, sqrt = 4.8119 -> ratio in [0.2078, 4.8119]
#   demonstrations (relative): t * sqrt(2) * CV_max, CV = s / Mean of the most variable
#     approach of that table: power (Pairnet) CV 0.03260 -> rtol 0.2123;
#     distance (Tripletnet) CV 0.16921 -> rtol 1.1018
version: 1

x-justifications:
  n_exact: &n_exact >-
    Number of trajectories is a design constant of the experiment (section 5.1: 200
    training trajectories t_0..t_199, 100 extrapolation trajectories t_200..t_299); it must
    be equal.
  best_exact: &best_exact >-
    Analytic: NDCG of the identity ranking is 1 by definition (eq. 2.27a); must equal the
    printed digits.
  worst_exact: &worst_exact >-
    Analytic: NDCG of the reversed ranking of N items with relevance = checkpoint index
    (eq. 5.1a); depends only on N, so it must equal the printed digits.
  random_stat: &random_stat >-
    The Random column is NDCG of random rankings, which has a sampling distribution, not
    one value; the thesis does not say how many permutations it used. Passes if the printed
    value is a plausible draw: inside the central 99 % of NDCG over 20000 random
    permutations of that N (fixed seed). The regenerated cell (the mean over permutations)
    is shown beside it.
  seed_mean: &seed_mean >-
    Mean over 3 seeds. Tolerance = the thesis' own span of the 3 seeds for that column
    (printed Span row) plus half a unit of the printed last digit: a regenerated mean
    farther from the printed mean than the whole printed seed-to-seed range is beyond what
    the thesis' seed variation explains (for normal seeds the span of 3 is about 1.7 sigma
    while the difference of two 3-seed means has sd 0.8 sigma, so ~2 sd).
  span_report: &span_report >-
    A span of 3 seeds has no usable precision (for normal data the central 99 % of
    range/sigma for n=3 is about 0.13-4.4, a factor 33), so any band narrow enough to mean something
    would fail by chance; shown, not judged. Its column's Mean row uses it as tolerance.
  seed_report: &seed_report >-
    Per-seed values: seed k of our run is not the same random stream as the thesis' seed k
    (different code base and libraries), so single seeds are exchangeable draws and only
    their distribution is comparable; judged through the Mean row of the summary table.
  agent_report: &agent_report >-
    Per-agent values: agent a of our run is an independent draw, not the thesis' agent a;
    judged through the Mean, Max and Std rows.
  policy_mean: &policy_mean >-
    Mean of 5 agents vs mean of 5 agents: 99 % two-sided t bound for the difference of two
    independent means with the thesis' agent spread, t_{0.995,4} * s * sqrt(2/5) with
    s = printed (population) Std * sqrt(5/4), i.e. 3.2556 * printed Std (+ half a unit).
  policy_max: &policy_max >-
    Max of 5 agents: bounded by the 99 % t bound for the difference of two single draws,
    t_{0.995,4} * s * sqrt(2) = 7.2797 * printed Std (+ half a unit). Conservative (a max of
    5 varies less than one draw); no tighter bound follows from the thesis.
  policy_std: &policy_std >-
    Std of 5 agents vs std of 5 agents: central 99 % of the variance-ratio F(4, 4)
    distribution, F_{0.995}(4,4) = 23.155, so the ratio of standard deviations must lie in
    [1/sqrt(23.155), sqrt(23.155)] = [0.2078, 4.8119].
  demo_power: &demo_power >-
    Demonstration statistics come from one PPO run on the ground-truth reward; the thesis
    prints no spread for them. Its only evidence of run-to-run PPO spread is the 5-agent
    spread of table 5.3: rtol = t_{0.995,4} * sqrt(2) * CV of the most variable approach
    (Pairnet, s/Mean = 0.03260) = 0.2123.
  demo_distance: &demo_distance >-
    As for power: rtol = t_{0.995,4} * sqrt(2) * CV of the most variable approach of table
    5.4 (Tripletnet, s/Mean = 0.16921) = 1.1018. This is lenient - the thesis gives no basis
    for a tighter band - and says so.
  corr_mean: &corr_mean >-
    Mean correlation over 3 seeds; tolerance = the printed span of the 3 seeds for that
    column plus half a unit of the printed last digit (same reasoning as the NDCG means).

tables:
  table_5_1: &ndcg_summary
    default: {kind: report_only, justification: *span_report}
    rules:
      - {columns: [Number of trajectories], kind: exact, justification: *n_exact}
      - {columns: [Best], kind: exact, justification: *best_exact}
      - {columns: [Worst], kind: exact, justification: *worst_exact}
      - columns: [Random]
        kind: statistical
        coverage: 0.99
        n_permutations: 20000
        seed: 20240
        justification: *random_stat
      - columns: [Pair, Triplet, Naive Triplet]
        rows: [Mean]
        kind: absolute
        atol_from: {row: Span}
        justification: *seed_mean
  table_5_2: *ndcg_summary
  table_A_4: &ndcg_seeds
    default: {kind: report_only, justification: *seed_report}
    rules:
      - {columns: [Number of trajectories], kind: exact, justification: *n_exact}
      - {columns: [Best], kind: exact, justification: *best_exact}
      - {columns: [Worst], kind: exact, justification: *worst_exact}
      - columns: [Random]
        kind: statistical
        coverage: 0.99
        n_permutations: 20000
        seed: 20240
        justification: *random_stat
  table_A_5: *ndcg_seeds
  table_5_3: &policy
    default: {kind: report_only, justification: *agent_report}
    rules:
      - {columns: [tau], rows: [Mean, Max], kind: relative, rtol: 0.2123, justification: *demo_power}
      - columns: [Pairnet, NaiveTripletnet, Tripletnet]
        rows: [Mean]
        kind: absolute
        atol_from: {row: Std, multiplier: 3.2556}
        justification: *policy_mean
      - columns: [Pairnet, NaiveTripletnet, Tripletnet]
        rows: [Max]
        kind: absolute
        atol_from: {row: Std, multiplier: 7.2797}
        justification: *policy_max
      - columns: [Pairnet, NaiveTripletnet, Tripletnet]
        rows: [Std]
        kind: ratio
        min_ratio: 0.2078
        max_ratio: 4.8119
        justification: *policy_std
  table_5_4:
    default: {kind: report_only, justification: *agent_report}
    rules:
      - {columns: [tau], rows: [Mean, Max], kind: relative, rtol: 1.1018, justification: *demo_distance}
      - columns: [Pairnet, NaiveTripletnet, Tripletnet]
        rows: [Mean]
        kind: absolute
        atol_from: {row: Std, multiplier: 3.2556}
        justification: *policy_mean
      - columns: [Pairnet, NaiveTripletnet, Tripletnet]
        rows: [Max]
        kind: absolute
        atol_from: {row: Std, multiplier: 7.2797}
        justification: *policy_max
      - columns: [Pairnet, NaiveTripletnet, Tripletnet]
        rows: [Std]
        kind: ratio
        min_ratio: 0.2078
        max_ratio: 4.8119
        justification: *policy_std
  table_5_5: &corr_summary
    default: {kind: report_only, justification: *span_report}
    rules:
      - {columns: [Number of trajectories], kind: exact, justification: *n_exact}
      - columns: [Pairnet, Tripletnet, NaiveTripletnet]
        rows: [Mean]
        kind: absolute
        atol_from: {row: Span}
        justification: *corr_mean
  table_5_6: *corr_summary
  table_A_6: &corr_seeds
    default: {kind: report_only, justification: *seed_report}
    rules:
      - {columns: [Number of trajectories], kind: exact, justification: *n_exact}
  table_A_7: *corr_seeds
