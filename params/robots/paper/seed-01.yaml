format: 2
body:
  core:
    front:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            rotation: 1
            attachment:
              type: hinge
              rotation: 1
              attachment:
                type: hinge
                rotation: 1
                attachment:
                  type: hinge
                  rotation: 1
    left:
      type: hinge
    right:
      type: hinge
  servo:
    range: 1.0471975511965979
    effort: 0.948013269
    velocity: 6.338968228
    armature: 0.002
    kp: 5.0
    kd: 0.05
controller:
  brains:
    follow:
      weights:
        oscillators:
        - w_yx: -0.5672984864428299
          w_xy: 0.8228471683282558
          w_out: 1.4150416050058152
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.08707101877849366
          w_xy: 0.2725094438533677
          w_out: 1.9910934825304611
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7015601483823981
          w_xy: -0.40264339284403367
          w_out: 1.655182262727454
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.994719831883477
          w_xy: -0.8933770051914591
          w_out: 0.5611624175874014
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8322767087776002
          w_xy: -0.9749249776460369
          w_out: -0.7898817315027045
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.28863317904597624
          w_xy: -0.6099366070926358
          w_out: -1.779143273847368
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.38721047602570324
          w_xy: 0.03441568195985974
          w_out: -1.9535194153591817
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9983240466758293
          w_xy: 0.9537634644175693
          w_out: -0.24674389777127662
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.8792840118214165
          w_xy: 0.991134308738379
          w_out: 0.6193450989534611
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.681659501954626
        - from: 1
          to: 0
          weight: -0.9539286758804142
        - from: 0
          to: 2
          weight: 0.8615496669974275
        - from: 2
          to: 0
          weight: -0.936557726778157
        - from: 0
          to: 7
          weight: -0.9371661824537347
        - from: 7
          to: 0
          weight: -0.1878165510306707
        - from: 0
          to: 8
          weight: -0.9151278443065713
        - from: 8
          to: 0
          weight: 0.3033336666139734
        - from: 1
          to: 2
          weight: 0.9915145233514709
        - from: 2
          to: 1
          weight: -0.5443931675919788
        - from: 1
          to: 3
          weight: 0.3409349258267059
        - from: 3
          to: 1
          weight: -0.9452998027729096
        - from: 2
          to: 3
          weight: 0.8472348375160926
        - from: 3
          to: 2
          weight: 0.11448597204129837
        - from: 2
          to: 4
          weight: -0.33583525137555303
        - from: 4
          to: 2
          weight: -0.5210744949638669
        - from: 3
          to: 4
          weight: 0.31490360444591853
        - from: 4
          to: 3
          weight: 0.7209281052861761
        - from: 3
          to: 5
          weight: -0.8587857517402259
        - from: 5
          to: 3
          weight: 0.14181399693724692
        - from: 4
          to: 5
          weight: -0.361660166669215
        - from: 5
          to: 4
          weight: 0.9971698568735455
        - from: 4
          to: 6
          weight: -0.9883941408633223
        - from: 6
          to: 4
          weight: 0.7397486667169886
        - from: 5
          to: 6
          weight: -0.8725759013312694
        - from: 6
          to: 5
          weight: 0.8166866383804304
        - from: 7
          to: 8
          weight: -0.9999997630364885
        - from: 8
          to: 7
          weight: -0.8498837776800026
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.5704383561820562
          w_xy: -0.5332908519960139
          w_out: 1.6676861489692043
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9845825025146548
          w_xy: 0.9913962080096729
          w_out: 0.30589194418791216
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.25262157336509244
          w_xy: -0.2954649821100323
          w_out: -1.9233959563132528
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7734039635451714
          w_xy: -0.7444028004099749
          w_out: 1.3019673629308361
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.8991471922148941
          w_xy: 0.9177471320520728
          w_out: 0.8350187372689889
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.021763524286104376
          w_xy: -0.022786224298123544
          w_out: -1.999999738391352
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.917340370257231
          w_xy: -0.8986990298183247
          w_out: 0.8368773603870822
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7947082471589226
          w_xy: 0.8209542434381824
          w_out: 1.1782779333332698
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.14603462659235875
          w_xy: 0.18995093338440827
          w_out: 1.9715622396645824
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.5704383561820562
        - from: 1
          to: 0
          weight: -0.9845825025146548
        - from: 0
          to: 2
          weight: 0.5704383561820562
        - from: 2
          to: 0
          weight: 0.25262157336509244
        - from: 0
          to: 7
          weight: 0.9940898727020903
        - from: 7
          to: 0
          weight: -0.9795240426200954
        - from: 0
          to: 8
          weight: -0.24541017661700965
        - from: 8
          to: 0
          weight: 0.6506374190405763
        - from: 1
          to: 2
          weight: -0.9845825025146548
        - from: 2
          to: 1
          weight: 0.25262157336509244
        - from: 1
          to: 3
          weight: -0.9845825025146548
        - from: 3
          to: 1
          weight: 0.7734039635451714
        - from: 2
          to: 3
          weight: 0.25262157336509244
        - from: 3
          to: 2
          weight: 0.7734039635451714
        - from: 2
          to: 4
          weight: 0.25262157336509244
        - from: 4
          to: 2
          weight: -0.8991471922148941
        - from: 3
          to: 4
          weight: 0.7734039635451714
        - from: 4
          to: 3
          weight: -0.8991471922148941
        - from: 3
          to: 5
          weight: 0.7734039635451714
        - from: 5
          to: 3
          weight: -0.021763524286104376
        - from: 4
          to: 5
          weight: -0.8991471922148941
        - from: 5
          to: 4
          weight: -0.021763524286104376
        - from: 4
          to: 6
          weight: -0.8991471922148941
        - from: 6
          to: 4
          weight: 0.917340370257231
        - from: 5
          to: 6
          weight: -0.021763524286104376
        - from: 6
          to: 5
          weight: 0.917340370257231
        - from: 7
          to: 8
          weight: -0.49088160595886554
        - from: 8
          to: 7
          weight: 0.9999726899602701
  tree:
    initial: rotate
    transitions:
    - from: rotate
      to: follow
      when:
        angle_below: 0.2
    - from: follow
      to: stop
      when:
        distance_below: 0.3
      reached: true
    - from: follow
      to: rotate
      when:
        any:
        - angle_above: 0.8
        - lost_for: 1.0
    - from: stop
      to: rotate
      when:
        not: all_reached
physics:
  control_period: 0.016666666666666666
  steps_per_control: 1
  solver_iterations: 2
  friction: 1.0
  self_collision: true
  max_speed: 5.0
  max_penetration: 0.01
  refinements: 2
  refine: checkpoint
  prediction_distance: 0.005
  stabilization_iterations: 1
  ccd: false
provenance:
  body_individual: 14511
  body_phase1_objectives:
    follow: 0.3455718891431546
    rotation: 28.224622285360613
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-sweep/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 67.49133415759016
      generation: 88
      individual: 19587
    follow:
      fitness: 2.3857618824513827
      generation: 171
      individual: 33820
  params:
    seed: 1
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: sum
      target:
      - 5.0
      - 0.0
      steering: 1.0
      follow:
        p1: 0.01
        epsilon: 1e-6
        penalise_retreat: true
      physics:
        control_period: 0.016666666666666666
        steps_per_control: 1
        solver_iterations: 2
        friction: 1.0
        self_collision: true
        max_speed: 5.0
        max_penetration: 0.01
        refinements: 2
        refine: checkpoint
        prediction_distance: 0.005
        stabilization_iterations: 1
        ccd: false
    evolve:
      population: 100
      offspring: 50
      generations: 300
      tournament: 2
    learn:
      population: 100
      offspring: 50
      generations: 200
      tournament: 2
    neat:
      add_connection: 0.08
      add_node: 0.01
      weights: 0.9
      remove_connection: 0.02
      activation: 0.03
      max_weight: 8.0
      perturb_power: 0.2
      replace_power: 1.0
      replace_rate: 0.2
      hidden_activations:
      - tanh
      - step
      - gauss
      - sine
      - linear
      slope_range:
      - 0.05
      - 6.0
      initial_mutations: 5
    body:
      max_modules: 10
    brain:
      weight_scale: 1.0
      output_scale: 2.0
