# Qualitative claims of the thesis (sections 5.1-5.3, chapter 6) as named assertions.
# `repro compare-tables` judges each on the REGENERATED tables (repro/tables/); it also
# evaluates them on the printed tables, which checks that the encoding matches the thesis.
#
# Language (src/snake_trex/compare.py, no eval):
#   conditions  {lhs: EXPR, op: '>'|'>='|'<'|'<=', rhs: EXPR}
#               {argmax|argmin: {table, row, columns: [...]}, expect: COLUMN}  (strict)
#               {all: [COND, ...]}   {any: [COND, ...]}
#   expressions a number | {cell: [table, row, column]}
#               {min_of|max_of: {table, rows: [...], columns: [...]}}
#               {abs_diff: [E, E]}  {sub: [E, E]}  {mul: [E, E]}  {max: [E, ...]}
#               {random_quantile: {n: E, q: Q, mean_of: K or TABLE}} - quantile Q of NDCG of
#                 random rankings of n items, averaged over K rankings (or over as many as
#                 TABLE has rows, i.e. the number of seeds averaged in the Mean row)
# `quote` is the thesis' sentence; `reading` says how it is made testable.
version: 1
random_reference: {n_permutations: 20000, seed: 20241}

claims:
  - id: train_pair_triplet_near_perfect
    section: "5.1"
    quote: >-
      As expected, the Pairnet and Tripletnet perform well on the training data 5.1 with
      both close to perfect ranking scores.
    reading: >-
      Table 5.1 Mean of Pair and of Triplet close the gap from Random to Best by at least
      90 %: Best - score <= 0.1 * (Best - Random).
    assert:
      all:
        - lhs: {sub: [{cell: [table_5_1, Mean, Best]}, {cell: [table_5_1, Mean, Pair]}]}
          op: "<="
          rhs: {mul: [0.1, {sub: [{cell: [table_5_1, Mean, Best]}, {cell: [table_5_1, Mean, Random]}]}]}
        - lhs: {sub: [{cell: [table_5_1, Mean, Best]}, {cell: [table_5_1, Mean, Triplet]}]}
          op: "<="
          rhs: {mul: [0.1, {sub: [{cell: [table_5_1, Mean, Best]}, {cell: [table_5_1, Mean, Random]}]}]}

  - id: train_naive_triplet_largest_span
    section: "5.1"
    quote: >-
      On the other hand, NaiveTriplet also performs relatively well but has a much larger
      span.
    reading: >-
      Table 5.1: Naive Triplet has the largest Span of the three approaches ("much" is not
      quantified by the thesis, so only the order is tested).
    assert:
      argmax: {table: table_5_1, row: Span, columns: [Pair, Triplet, Naive Triplet]}
      expect: Naive Triplet

  - id: train_all_above_random
    section: "6"
    quote: >-
      The results confirm the assumption that a ranking is learnt because high NDCG scores
      are obtained.
    reading: >-
      Every approach's training Mean NDCG (table 5.1) is above the 99.5 % quantile of the
      mean NDCG of as many random rankings as there are seeds (N from the table).
    assert:
      all:
        - &train_above
          lhs: {cell: [table_5_1, Mean, Pair]}
          op: ">"
          rhs: {random_quantile: {n: {cell: [table_5_1, Mean, Number of trajectories]}, q: 0.995, mean_of: table_A_4}}
        - {<<: *train_above, lhs: {cell: [table_5_1, Mean, Triplet]}}
        - {<<: *train_above, lhs: {cell: [table_5_1, Mean, Naive Triplet]}}

  - id: extrapolation_triplet_highest
    section: "5.1"
    quote: >-
      ... still manages to rank unseen data better than the other approaches.
    reading: Table 5.2 Mean NDCG is highest for Triplet.
    assert:
      argmax: {table: table_5_2, row: Mean, columns: [Pair, Triplet, Naive Triplet]}
      expect: Triplet

  - id: extrapolation_only_triplet_above_random
    section: "5.1"
    quote: >-
      On the extrapolation data, seen at table 5.2, the Tripletnet is the only network able
      to significantly perform better than random.
    reading: >-
      Table 5.2: Triplet's Mean NDCG is above the 99.5 % quantile (one-sided 0.5 % level) of
      the mean NDCG of as many random rankings of N items as there are seeds; Pair's and
      Naive Triplet's are not.
    assert:
      all:
        - &test_above
          lhs: {cell: [table_5_2, Mean, Triplet]}
          op: ">"
          rhs: {random_quantile: {n: {cell: [table_5_2, Mean, Number of trajectories]}, q: 0.995, mean_of: table_A_5}}
        - {<<: *test_above, lhs: {cell: [table_5_2, Mean, Pair]}, op: "<="}
        - {<<: *test_above, lhs: {cell: [table_5_2, Mean, Naive Triplet]}, op: "<="}

  - id: extrapolation_triplet_most_stable
    section: "6"
    quote: >-
      ... while the Triplet approach yields also stable result on unseen data.
    reading: Table 5.2 Span is smallest for Triplet.
    assert:
      argmin: {table: table_5_2, row: Span, columns: [Pair, Triplet, Naive Triplet]}
      expect: Triplet

  - id: pair_naive_farther_than_demonstrations
    section: "5.2"
    quote: >-
      Concerning the cumulative distances, both, Pairnet and NaiveTripletnet outperform the
      demonstrations by a fair margin.
    reading: >-
      Table 5.4 Mean distance of Pairnet and of NaiveTripletnet is above the demonstrations'
      mean (column tau); "fair margin" is not quantified, so only the order is tested.
    assert:
      all:
        - {lhs: {cell: [table_5_4, Mean, Pairnet]}, op: ">", rhs: {cell: [table_5_4, Mean, tau]}}
        - {lhs: {cell: [table_5_4, Mean, NaiveTripletnet]}, op: ">", rhs: {cell: [table_5_4, Mean, tau]}}

  - id: triplet_least_distance
    section: "5.2"
    quote: On the other hand, the Tripletnet covers a lot less cumulative distance.
    reading: Table 5.4 Mean distance is lowest for Tripletnet among the three approaches.
    assert:
      argmin: {table: table_5_4, row: Mean, columns: [Pairnet, NaiveTripletnet, Tripletnet]}
      expect: Tripletnet

  - id: triplet_most_power_efficient
    section: "5.2"
    quote: >-
      The learnt networks achieve half of the maximum possible power efficiency with the
      exception of the Tripletnet which obtains around 700.
    reading: Table 5.3 Mean power efficiency is highest for Tripletnet among the approaches.
    assert:
      argmax: {table: table_5_3, row: Mean, columns: [Pairnet, NaiveTripletnet, Tripletnet]}
      expect: Tripletnet

  - id: naive_power_close_to_pair
    section: "5.2"
    quote: >-
      It is interesting to see that NaiveTripletnet manages to obtain a power efficiency
      quite close to the Pairnet.
    reading: >-
      Table 5.3: |Mean NaiveTripletnet - Mean Pairnet| is smaller than the larger of the two
      agent Stds, i.e. within the agent-to-agent spread.
    assert:
      lhs: {abs_diff: [{cell: [table_5_3, Mean, NaiveTripletnet]}, {cell: [table_5_3, Mean, Pairnet]}]}
      op: "<"
      rhs: {max: [{cell: [table_5_3, Std, NaiveTripletnet]}, {cell: [table_5_3, Std, Pairnet]}]}

  - id: demonstrations_power_high
    section: "5.2"
    quote: >-
      ... the mean cumulative power efficiency of the demonstrations is relatively high and
      the maximum is almost the highest possible value which is 1000.
    reading: >-
      Table 5.3: the demonstrations' Mean power is above every approach's Mean, and their
      Max is at least 99 % of 1000 (Λ = 1000 steps, r_p <= 1 per step).
    assert:
      all:
        - lhs: {cell: [table_5_3, Mean, tau]}
          op: ">"
          rhs: {max_of: {table: table_5_3, rows: [Mean], columns: [Pairnet, NaiveTripletnet, Tripletnet]}}
        - {lhs: {cell: [table_5_3, Max, tau]}, op: ">=", rhs: 990}

  - id: every_agent_moves_one_meter
    section: "5"
    quote: >-
      Note that only network are considered in the evaluation on where policy could be
      learnt that made the agent move for at least one meter when run for 1000 timesteps.
    reading: >-
      Every agent of table 5.4 moves at least 1.0 (metres in 1000 steps); agents the
      pipeline left out by this very rule have empty cells and are skipped.
    assert:
      lhs: {min_of: {table: table_5_4, rows: [g_0, g_1, g_2, g_3, g_4], columns: [Pairnet, NaiveTripletnet, Tripletnet]}}
      op: ">="
      rhs: 1.0

  - id: triplet_highest_correlation
    section: "5.3"
    quote: What can be seen for both coefficients is that Tripletnet is performing best.
    reading: Tripletnet has the highest Mean in table 5.5 (Pearson) and in table 5.6 (Spearman).
    assert:
      all:
        - argmax: {table: table_5_5, row: Mean, columns: [Pairnet, Tripletnet, NaiveTripletnet]}
          expect: Tripletnet
        - argmax: {table: table_5_6, row: Mean, columns: [Pairnet, Tripletnet, NaiveTripletnet]}
          expect: Tripletnet

  - id: strong_correlation_every_approach
    section: "6"
    quote: >-
      As it turns out, there exists a strong correlation between the ground-truth and the
      predictions in each ranking approach.
    reading: >-
      Every Mean of tables 5.5 and 5.6 is at least 0.7, the usual lower limit of a "strong"
      correlation (e.g. Dancey & Reidy's 0.7-0.9 band).
    assert:
      all:
        - lhs: {min_of: {table: table_5_5, rows: [Mean], columns: [Pairnet, Tripletnet, NaiveTripletnet]}}
          op: ">="
          rhs: 0.7
        - lhs: {min_of: {table: table_5_6, rows: [Mean], columns: [Pairnet, Tripletnet, NaiveTripletnet]}}
          op: ">="
          rhs: 0.7
