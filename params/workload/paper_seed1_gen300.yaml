source: runs/paper-sweep/seed-01 generation 300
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
cases:
- name: individual 21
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
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.796775106213862
        w_xy: -0.5152547623017892
        w_out: -1.4881832702272342
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.22256156677637168
        w_xy: -0.5688243899042789
        w_out: 1.8304273620862999
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9800716379414487
        w_xy: 0.9837253043710676
        w_out: -0.019314146821474382
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5846026470689919
        w_xy: -0.24134889866291948
        w_out: -1.814520679827854
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4986064901238025
        w_xy: -0.7849559629167256
        w_out: 1.513711190200566
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9952433594808936
        w_xy: 0.887820379096436
        w_out: 0.5678633381324267
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3210528008312204
        w_xy: 0.053767740967504016
        w_out: -1.981390232375488
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7308317373569345
        w_xy: -0.9321022404299957
        w_out: 1.063963588923072
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9229488275094169
        w_xy: 0.7138899924002713
        w_out: 1.1051345582321195
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.8268671738888714
      - from: 1
        to: 0
        weight: 0.27252445730524233
      - from: 0
        to: 2
        weight: 0.8547603059350525
      - from: 2
        to: 0
        weight: -0.9953161038560006
      - from: 1
        to: 2
        weight: 0.17200680541957744
      - from: 2
        to: 1
        weight: -0.989008935188063
      - from: 1
        to: 3
        weight: 0.12099461643137918
      - from: 3
        to: 1
        weight: 0.4979565937250718
      - from: 2
        to: 3
        weight: -0.9685279795868731
      - from: 3
        to: 2
        weight: 0.542000306755734
      - from: 2
        to: 4
        weight: -0.9544086588416691
      - from: 4
        to: 2
        weight: 0.585210631007673
      - from: 3
        to: 4
        weight: 0.6256503198008758
      - from: 4
        to: 3
        weight: 0.5426300843263733
      - from: 3
        to: 5
        weight: 0.6650341645047009
      - from: 5
        to: 3
        weight: -0.9799224629786797
      - from: 4
        to: 5
        weight: 0.4532569228864811
      - from: 5
        to: 4
        weight: -0.9888978277819539
      - from: 4
        to: 6
        weight: 0.4067019833375941
      - from: 6
        to: 4
        weight: 0.22183072580674942
      - from: 5
        to: 6
        weight: -0.9989421830365833
      - from: 6
        to: 5
        weight: 0.27180317425823525
      - from: 5
        to: 7
        weight: -0.9999844619539272
      - from: 7
        to: 5
        weight: 0.7972278348812529
      - from: 6
        to: 7
        weight: 0.36944863314948373
      - from: 7
        to: 6
        weight: 0.7650470530246787
      - from: 6
        to: 8
        weight: 0.4168619693811794
      - from: 8
        to: 6
        weight: -0.8784090346629932
      - from: 7
        to: 8
        weight: 0.6946728786429796
      - from: 8
        to: 7
        weight: -0.901878139396927
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 834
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9173170034059143
        w_xy: -0.9941895201914474
        w_out: -0.5116097537822937
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9321620322688126
        w_xy: 0.7825086324316572
        w_out: -0.995988452634857
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4081028344173878
        w_xy: -0.11844157696721762
        w_out: 1.9277829164588938
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.35188996165873637
        w_xy: -0.6140992676420005
        w_out: -1.7450819107144242
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9084471090905135
        w_xy: 0.9916152565949978
        w_out: 0.5535090725077693
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9398101702069371
        w_xy: -0.7958557477755789
        w_out: 0.9580600414248422
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.427847440847937
        w_xy: 0.13999379808837825
        w_out: -1.9157526962258793
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.331463696062773
        w_xy: 0.5968017735357658
        w_out: 1.7659048273878126
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8991480764365183
        w_xy: -0.9885725671326028
        w_out: -0.5951469209050365
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9480090128282629
      - from: 1
        to: 0
        weight: -0.9597107333848919
      - from: 0
        to: 2
        weight: 0.9717537520194888
      - from: 2
        to: 0
        weight: 0.5577213615979741
      - from: 1
        to: 2
        weight: -0.8977821919444215
      - from: 2
        to: 1
        weight: 0.4846880615776544
      - from: 1
        to: 3
        weight: -0.8568231573173103
      - from: 3
        to: 1
        weight: 0.18721518420674854
      - from: 2
        to: 3
        weight: 0.32852691768094455
      - from: 3
        to: 2
        weight: 0.27054388284544867
      - from: 2
        to: 4
        weight: 0.24654346552612388
      - from: 4
        to: 2
        weight: -0.8239183429161439
      - from: 3
        to: 4
        weight: 0.43065729425528465
      - from: 4
        to: 3
        weight: -0.8693682104272412
      - from: 3
        to: 5
        weight: 0.5062686520038004
      - from: 5
        to: 3
        weight: 0.9842954315921176
      - from: 4
        to: 5
        weight: -0.9408686580111874
      - from: 5
        to: 4
        weight: 0.9655908583096384
      - from: 4
        to: 6
        weight: -0.9663952631805394
      - from: 6
        to: 4
        weight: -0.5756287810272462
      - from: 5
        to: 6
        weight: 0.9071422952420483
      - from: 6
        to: 5
        weight: -0.5035833092881185
      - from: 5
        to: 7
        weight: 0.867826632568554
      - from: 7
        to: 5
        weight: -0.16582205552187237
      - from: 6
        to: 7
        weight: -0.3489761889366732
      - from: 7
        to: 6
        weight: -0.24955728794137094
      - from: 6
        to: 8
        weight: -0.2675475437348746
      - from: 8
        to: 6
        weight: 0.8114073627856009
      - from: 7
        to: 8
        weight: -0.41094104724780184
      - from: 8
        to: 7
        weight: 0.8584230996471072
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 1001
  body:
    core:
      right:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.08239889053479384
        w_xy: 0.8140968141884932
        w_out: -1.8142960292360477
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.41353126015962527
        w_xy: 0.5706815368008197
        w_out: -1.991814751638771
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6962542157554978
        w_xy: 0.2604602849796536
        w_out: -1.9361646806016708
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.897471220418167
        w_xy: -0.08025135774645473
        w_out: -1.6538604078596895
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.993627108609187
        w_xy: -0.41156849616825775
        w_out: -1.1779494578394833
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9734655361262731
        w_xy: -0.6947059885710541
        w_out: -0.5641436289950507
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8393466870808352
        w_xy: -0.8965187709237509
        w_out: 0.11570282395426408
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6069709825003483
        w_xy: -0.9933819338700961
        w_out: 0.7820047001115833
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3035411341918129
        w_xy: -0.9739563371540096
        w_out: 1.356762374058698
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9176919208823215
      - from: 1
        to: 0
        weight: 0.994978515823774
      - from: 0
        to: 2
        weight: -0.670318115623169
      - from: 2
        to: 0
        weight: -0.1177469774718748
      - from: 1
        to: 2
        weight: -0.7300497608783081
      - from: 2
        to: 1
        weight: 0.9030006097606734
      - from: 1
        to: 3
        weight: -0.8812375567115894
      - from: 3
        to: 1
        weight: -0.4456116956166965
      - from: 2
        to: 3
        weight: -0.4569454253607471
      - from: 3
        to: 2
        weight: 0.7053142975919902
      - from: 2
        to: 4
        weight: -0.9889962507158532
      - from: 4
        to: 2
        weight: -0.7213115518816007
      - from: 3
        to: 4
        weight: -0.1303494619638607
      - from: 4
        to: 3
        weight: 0.42506142965798255
      - from: 3
        to: 5
        weight: -0.9809795884495626
      - from: 5
        to: 3
        weight: -0.912572157905958
      - from: 4
        to: 5
        weight: 0.2115056648399834
      - from: 5
        to: 4
        weight: 0.0950493857716847
      - from: 4
        to: 6
        weight: -0.8581260284046572
      - from: 6
        to: 4
        weight: -0.9970038789596423
      - from: 5
        to: 6
        weight: 0.5286011996005155
      - from: 6
        to: 5
        weight: -0.24608947127801017
      - from: 5
        to: 7
        weight: -0.634817237521744
      - from: 7
        to: 5
        weight: -0.9647228428050677
      - from: 6
        to: 7
        weight: 0.7838168312122791
      - from: 7
        to: 6
        weight: -0.5584202350806129
      - from: 6
        to: 8
        weight: -0.33719452301417463
      - from: 8
        to: 6
        weight: -0.819507980311663
      - from: 7
        to: 8
        weight: 0.9472761262163203
      - from: 8
        to: 7
        weight: -0.8053803752652308
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 1047
  body:
    core:
      front:
        type: hinge
        rotation: 1
        attachment:
          type: brick
          rotation: 1
          front:
            type: brick
            rotation: 1
      left:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
      back:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
      right:
        type: hinge
        rotation: 1
        attachment:
          type: brick
          rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.5663227635104979
        w_xy: -0.3535024633623758
        w_out: -1.7724404024475768
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9189237467329983
        w_xy: 0.986462907088618
        w_out: -0.5624892760623368
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7406503127357723
        w_xy: -0.5591109540378358
        w_out: -1.511922000705277
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6038322671509747
        w_xy: 0.776457528133439
        w_out: -1.4376823396801184
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9561228465741046
        w_xy: -0.998398483565885
        w_out: 0.35208599457517664
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.899699395484028
        w_xy: -0.769690197814068
        w_out: -1.0827611580269805
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9922066805647297
      - from: 1
        to: 0
        weight: 0.7723692308231479
      - from: 0
        to: 3
        weight: -0.901451495428153
      - from: 3
        to: 0
        weight: 0.920506102800724
      - from: 0
        to: 5
        weight: 0.02942005851524995
      - from: 5
        to: 0
        weight: 0.9927008487620061
      - from: 1
        to: 2
        weight: 0.9453293427750774
      - from: 2
        to: 1
        weight: -0.9999996058399687
      - from: 1
        to: 3
        weight: -0.9860612964798108
      - from: 3
        to: 1
        weight: -0.07561485140356979
      - from: 1
        to: 5
        weight: 0.3050108157972324
      - from: 5
        to: 1
        weight: -0.348727076518846
      - from: 3
        to: 4
        weight: 0.9257571326264201
      - from: 4
        to: 3
        weight: 0.036782377867882084
      - from: 3
        to: 5
        weight: 0.9853826614389946
      - from: 5
        to: 3
        weight: -0.8009172797470212
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 1058
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.3122143619650492
        w_xy: -0.761551833458789
        w_out: 1.925343500307734
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.2763781666641316
        w_xy: -0.785314381004244
        w_out: 1.903694542340856
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.24015336859667752
        w_xy: -0.8079727337258376
        w_out: 1.8793688860850988
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.20359090180323078
        w_xy: -0.8294950327446319
        w_out: 1.852400734739047
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.1667421751049691
        w_xy: -0.849851016535117
        w_out: 1.822828006993413
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.12965899982009826
        w_xy: -0.8690120634745648
        w_out: 1.7906922837152917
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.09239351691431598
        w_xy: -0.8869512320865909
        w_out: 1.7560387494831946
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.054998123687771405
        w_xy: -0.9036432989223381
        w_out: 1.7189161290550699
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.017525400101606435
        w_xy: -0.9190647940260215
        w_out: 1.6793766188586365
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.31722819926893703
      - from: 1
        to: 0
        weight: -0.2712978162043252
      - from: 0
        to: 2
        weight: -0.322233185179181
      - from: 2
        to: 0
        weight: -0.22988479319437105
      - from: 1
        to: 2
        weight: -0.28145080553980484
      - from: 2
        to: 1
        weight: -0.23502235972670374
      - from: 1
        to: 3
        weight: -0.28651559129309817
      - from: 3
        to: 1
        weight: -0.19323645992565752
      - from: 2
        to: 3
        weight: -0.24527767663738917
      - from: 3
        to: 2
        weight: -0.19841644900122962
      - from: 2
        to: 4
        weight: -0.25039514086890186
      - from: 4
        to: 2
        weight: -0.15631642566178536
      - from: 3
        to: 4
        weight: -0.20875967395257128
      - from: 4
        to: 3
        weight: -0.16153155393361815
      - from: 3
        to: 5
        weight: -0.21392262122866332
      - from: 5
        to: 3
        weight: -0.1191766019832847
      - from: 4
        to: 5
        weight: -0.17194814378756812
      - from: 5
        to: 4
        weight: -0.12441953669677339
      - from: 4
        to: 6
        weight: -0.17714931472295886
      - from: 6
        to: 4
        weight: -0.08186920950658151
      - from: 5
        to: 6
        weight: -0.1348948451602318
      - from: 6
        to: 5
        weight: -0.08713257880974913
      - from: 5
        to: 7
        weight: -0.14012692662509266
      - from: 7
        to: 5
        weight: -0.04444670445896817
      - from: 6
        to: 7
        weight: -0.09765187702805288
      - from: 7
        to: 6
        weight: -0.04972310776768957
      - from: 6
        to: 8
        weight: -0.10290751243066475
      - from: 8
        to: 6
        weight: -0.006961704922283424
      - from: 7
        to: 8
        weight: -0.06027160503418121
      - from: 8
        to: 7
        weight: -0.012243723325912515
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 1327
  body:
    core:
      left:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            rotation: 1
      back:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            rotation: 1
      right:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9999018672913501
        w_xy: -0.70062830129615
        w_out: -0.7866846122415257
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.845037991338497
        w_xy: -0.9766877105706665
        w_out: 0.3460606618612149
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.41547642341144564
        w_xy: -0.9352538679165187
        w_out: 1.3663115084107447
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9990543188622136
        w_xy: -0.7404774513565836
        w_out: -0.6797073509377622
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7780970248746867
        w_xy: -0.9948691591546108
        w_out: 0.5698174572608428
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.25317238150598215
        w_xy: -0.8606104395358113
        w_out: 1.5967403320532687
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3898303210174789
        w_xy: 0.3709777976057425
        w_out: -1.9998961077601916
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.1767882830090172
        w_xy: 0.8181759809043547
        w_out: -1.6859819568005914
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.685938070475282
        w_xy: 0.9994085438559365
        w_out: -0.8240032726598473
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.5458312796436499
      - from: 1
        to: 0
        weight: 0.9033561915244369
      - from: 0
        to: 2
        weight: -0.41691090468048275
      - from: 2
        to: 0
        weight: 0.6428982243398059
      - from: 0
        to: 3
        weight: 0.9944335303592677
      - from: 3
        to: 0
        weight: 0.9908952220662697
      - from: 0
        to: 6
        weight: -0.44221189068461647
      - from: 6
        to: 0
        weight: 0.664104408284454
      - from: 1
        to: 2
        weight: -0.0007888041537201441
      - from: 2
        to: 1
        weight: 0.9909141399676548
      - from: 3
        to: 4
        weight: 0.5740391716441324
      - from: 4
        to: 3
        weight: 0.9721154339809263
      - from: 3
        to: 5
        weight: -0.29976146645142876
      - from: 5
        to: 3
        weight: 0.8693516494812583
      - from: 3
        to: 6
        weight: -0.3041140826383488
      - from: 6
        to: 3
        weight: 0.7296756202069022
      - from: 4
        to: 5
        weight: -0.024239897162537744
      - from: 5
        to: 4
        weight: 0.9214633935941112
      - from: 6
        to: 7
        weight: -0.5703876160551323
      - from: 7
        to: 6
        weight: 0.7377306602578108
      - from: 6
        to: 8
        weight: -0.9990493924536098
      - from: 8
        to: 6
        weight: 0.9517711509616504
      - from: 7
        to: 8
        weight: -0.9265545242126887
      - from: 8
        to: 7
        weight: 0.24888895334444255
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 1333
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.4543549903091395
        w_xy: -0.8871748989791817
        w_out: 1.4085723221167163
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9861747948552416
        w_xy: -0.7066708314464378
        w_out: 1.7774449260238645
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.13825117912585214
        w_xy: 0.46252655402083753
        w_out: -0.34048091024152527
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9030977357891878
        w_xy: 0.9846094797166857
        w_out: -1.9820446471246111
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6809351866906621
        w_xy: 0.129138995746064
        w_out: -0.8505573236590512
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.49391429820449073
        w_xy: -0.907008058555857
        w_out: 1.4709329049790887
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9777351676018528
        w_xy: -0.6741727707234014
        w_out: 1.7344613930623782
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.09362038166883348
        w_xy: 0.501888250911193
        w_out: -0.4286708967248059
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.921477376334784
        w_xy: 0.9757644108753579
        w_out: -1.9920557053299512
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.6914076860549018
      - from: 1
        to: 0
        weight: -0.1684296276113377
      - from: 0
        to: 2
        weight: 0.9099125777477702
      - from: 2
        to: 0
        weight: 0.7243703614676446
      - from: 1
        to: 2
        weight: -0.48134534509755167
      - from: 2
        to: 1
        weight: 0.8895632929611169
      - from: 1
        to: 3
        weight: 0.6690239610416255
      - from: 3
        to: 1
        weight: -0.43991493843173435
      - from: 2
        to: 3
        weight: -0.9806548079867651
      - from: 3
        to: 2
        weight: 0.7029805999762782
      - from: 2
        to: 4
        weight: -0.5078867615522762
      - from: 4
        to: 2
        weight: -0.988721375001231
      - from: 3
        to: 4
        weight: -0.10794378734711743
      - from: 4
        to: 3
        weight: -0.4671324594898493
      - from: 3
        to: 5
        weight: -0.9742201897836271
      - from: 5
        to: 3
        weight: -0.15422150648114177
      - from: 4
        to: 5
        weight: 0.9157898827546509
      - from: 5
        to: 4
        weight: -0.9836870009928049
      - from: 4
        to: 6
        weight: -0.07753571919430709
      - from: 6
        to: 4
        weight: 0.8960475237964879
      - from: 5
        to: 6
        weight: 0.6582546827966562
      - from: 6
        to: 5
        weight: -0.12397875996380414
      - from: 5
        to: 7
        weight: 0.9276278962208327
      - from: 7
        to: 5
        weight: 0.6926689434658716
      - from: 6
        to: 7
        weight: -0.5202354758484878
      - from: 7
        to: 6
        weight: 0.9091864373840631
      - from: 6
        to: 8
        weight: 0.6349602418126916
      - from: 8
        to: 6
        weight: -0.47981310834061036
      - from: 7
        to: 8
        weight: -0.97087142594919
      - from: 8
        to: 7
        weight: 0.670321553118953
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 1407
  body:
    core:
      back:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9847116064445095
        w_xy: -0.9485959388077135
        w_out: 0.49200960989805465
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.35881848653168447
        w_xy: -0.49161443748320305
        w_out: -1.8091008224123297
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8478294583613452
        w_xy: 0.7610547647677433
        w_out: -1.1821457538421114
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6822486380560523
        w_xy: 0.7819417615218364
        w_out: 1.3581356235526212
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5875651113189023
        w_xy: -0.46275946502545484
        w_out: 1.7002476034349032
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.906393094361687
        w_xy: -0.9584753348914099
        w_out: -0.7095248273781857
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.24179409220777298
        w_xy: 0.09712010236937056
        w_out: -1.9709172766410692
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9986327530680567
        w_xy: 0.995524730988236
        w_out: -0.04234108992322973
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.13916453037448512
        w_xy: 0.28265287132760397
        w_out: 1.954764989179809
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.6657511254597025
      - from: 1
        to: 0
        weight: 0.29571967596933424
      - from: 0
        to: 2
        weight: 0.06125105886829923
      - from: 2
        to: 0
        weight: -0.7140687430420917
      - from: 1
        to: 2
        weight: -0.8594599779884045
      - from: 2
        to: 1
        weight: 0.9941420663679681
      - from: 1
        to: 3
        weight: 0.9914804689311448
      - from: 3
        to: 1
        weight: 0.551021058600661
      - from: 2
        to: 3
        weight: 0.33788416097939233
      - from: 3
        to: 2
        weight: 0.08352583855146577
      - from: 2
        to: 4
        weight: 0.31697910892940967
      - from: 4
        to: 2
        weight: 0.9242723668000821
      - from: 3
        to: 4
        weight: 0.9883560953685027
      - from: 4
        to: 3
        weight: -0.9622786127541789
      - from: 3
        to: 5
        weight: -0.8705592149925928
      - from: 5
        to: 3
        weight: -0.19842945106002047
      - from: 4
        to: 5
        weight: 0.039154120166088824
      - from: 5
        to: 4
        weight: -0.4506160764081199
      - from: 4
        to: 6
        weight: -0.6490802125643163
      - from: 6
        to: 4
        weight: -0.9999692735191303
      - from: 5
        to: 6
        weight: -0.9734195737682768
      - from: 6
        to: 5
        weight: 0.7903775017056444
      - from: 5
        to: 7
        weight: 0.622947965547573
      - from: 7
        to: 5
        weight: -0.18303902761150104
      - from: 6
        to: 7
        weight: -0.41049441406099274
      - from: 7
        to: 6
        weight: 0.7521294440046904
      - from: 6
        to: 8
        weight: 0.8867225271853041
      - from: 8
        to: 6
        weight: 0.930143508618626
      - from: 7
        to: 8
        weight: 0.8168240825049043
      - from: 8
        to: 7
        weight: -0.5034550108186864
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 1491
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.6870397915672066
        w_xy: 0.010620434501478575
        w_out: 1.8543366212954013
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.998210395820232
        w_xy: -0.7731831179245852
        w_out: -0.616889977842203
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5953782874229882
        w_xy: 0.9827012268921022
        w_out: -1.0618074474405805
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.23331766095538276
        w_xy: -0.4893100647643601
        w_out: 1.9810122838269402
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8951255028494769
        w_xy: -0.35407616356558735
        w_out: -1.4832331353053023
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9166654815023811
        w_xy: 0.9441978072656649
        w_out: -0.07547714209978074
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2825304209790394
        w_xy: -0.858951013120369
        w_out: 1.5801999190460543
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.553693786110938
        w_xy: 0.15931134551907652
        w_out: -1.9546328959131392
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9938703594393428
        w_xy: 0.6542809851008347
        w_out: 0.9309506099446243
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7084113405134238
      - from: 1
        to: 0
        weight: 0.9995500986381514
      - from: 0
        to: 2
        weight: -0.7291522511949461
      - from: 2
        to: 0
        weight: -0.6422357733635017
      - from: 1
        to: 2
        weight: 0.9959820713275604
      - from: 2
        to: 1
        weight: -0.6190825886367919
      - from: 1
        to: 3
        weight: 0.9928671088475948
      - from: 3
        to: 1
        weight: -0.17490863348721022
      - from: 2
        to: 3
        weight: -0.5711439716420197
      - from: 3
        to: 2
        weight: -0.20420403995129233
      - from: 2
        to: 4
        weight: -0.5464012150406279
      - from: 4
        to: 2
        weight: 0.8669439057318836
      - from: 3
        to: 4
        weight: -0.26222357912298144
      - from: 4
        to: 3
        weight: 0.8814270339891059
      - from: 3
        to: 5
        weight: -0.2908960619777305
      - from: 5
        to: 3
        weight: -0.9388691260274891
      - from: 4
        to: 5
        weight: 0.9080271177331851
      - from: 5
        to: 4
        weight: -0.9281804437521827
      - from: 4
        to: 6
        weight: 0.9201203934316291
      - from: 6
        to: 4
        weight: 0.33923742243794325
      - from: 5
        to: 6
        weight: -0.9043344900679792
      - from: 6
        to: 5
        weight: 0.31102236006359196
      - from: 5
        to: 7
        weight: -0.8911984466801368
      - from: 7
        to: 5
        weight: 0.5030449696912133
      - from: 6
        to: 7
        weight: 0.2537869691303341
      - from: 7
        to: 6
        weight: 0.5286046637504084
      - from: 6
        to: 8
        weight: 0.22481759236391285
      - from: 8
        to: 6
        weight: -0.9855079545605775
      - from: 7
        to: 8
        weight: 0.5782900020645909
      - from: 8
        to: 7
        weight: -0.9901298711359757
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 1572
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
                attachment:
                  type: hinge
                  attachment:
                    type: brick
                    front:
                      type: brick
                    left:
                      type: brick
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.09403889456027618
        w_xy: 0.8114267082361662
        w_out: 1.8210820209120082
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.11948143181272358
        w_xy: 0.7962067915070603
        w_out: 1.8416418636980496
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.1448457341755779
        w_xy: 0.7804655289128991
        w_out: 1.8609958233130428
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.1701151934331131
        w_xy: 0.764213227627963
        w_out: 1.8791312270356244
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.1952732634716362
        w_xy: 0.7474605294480302
        w_out: 1.8960362000389992
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2203034711136597
        w_xy: 0.7302184038222709
        w_out: 1.9116996731664213
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.5328893814181923
      - from: 1
        to: 0
        weight: -0.7003995374266522
      - from: 0
        to: 2
        weight: -0.9384796407146798
      - from: 2
        to: 0
        weight: 0.9936155065065061
      - from: 1
        to: 2
        weight: 0.5110638273342153
      - from: 2
        to: 1
        weight: -0.7184327723152467
      - from: 1
        to: 3
        weight: -0.9293364124807564
      - from: 3
        to: 1
        weight: 0.9961768816554218
      - from: 2
        to: 3
        weight: 0.4889036352943683
      - from: 3
        to: 2
        weight: -0.7359955867563371
      - from: 2
        to: 4
        weight: -0.9195846668351997
      - from: 4
        to: 2
        weight: 0.9980859731216878
      - from: 3
        to: 4
        weight: 0.46642331550455485
      - from: 4
        to: 3
        weight: -0.7530764808471524
      - from: 3
        to: 5
        weight: -0.9092307890943927
      - from: 5
        to: 3
        weight: 0.9993415308570089
      - from: 4
        to: 5
        weight: 0.44363758778617834
      - from: 5
        to: 4
        weight: -0.7696642702401069
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 2025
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.7712113096517097
        w_xy: 0.9573454195164258
        w_out: -0.9440565235203675
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6734876912033486
        w_xy: -0.3353606366232149
        w_out: -1.714951933781019
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.705421055148904
        w_xy: -0.9245854122856436
        w_out: 1.1115831549008752
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7423973852572414
        w_xy: 0.42567959920910897
        w_out: 1.6063659275077706
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6328992948313172
        w_xy: 0.883002515471921
        w_out: -1.2685024640074007
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8042227255351057
        w_xy: -0.5119364988945647
        w_out: -1.482451116540147
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5543380702076584
        w_xy: -0.8329935353651419
        w_out: 1.413317042683487
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8583737415015508
        w_xy: 0.5933082261089834
        w_out: 1.3443899624228874
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.4704870545921929
        w_xy: 0.7750356844583542
        w_out: -1.54464499259864
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9971807014658924
      - from: 1
        to: 0
        weight: 0.9765621389142704
      - from: 0
        to: 2
        weight: -0.8577919450869078
      - from: 2
        to: 0
        weight: -0.43214999572602747
      - from: 1
        to: 2
        weight: 0.1236533379635466
      - from: 2
        to: 1
        weight: 0.1672805907127283
      - from: 1
        to: 3
        weight: -0.47148649953788635
      - from: 3
        to: 1
        weight: -0.8796179331849076
      - from: 2
        to: 3
        weight: 0.9851015132624558
      - from: 3
        to: 2
        weight: -0.9929030947774818
      - from: 2
        to: 4
        weight: 0.9038495304064135
      - from: 4
        to: 2
        weight: 0.5180762694283291
      - from: 3
        to: 4
        weight: -0.21988387062976192
      - from: 4
        to: 3
        weight: -0.07028795349715937
      - from: 3
        to: 5
        weight: 0.3831931403356813
      - from: 5
        to: 3
        weight: 0.8290091840381245
      - from: 4
        to: 5
        weight: -0.9636219584038552
      - from: 5
        to: 4
        weight: 0.9997692371130565
      - from: 4
        to: 6
        weight: -0.9412820990423306
      - from: 6
        to: 4
        weight: -0.5990587816782298
      - from: 5
        to: 6
        weight: 0.3140161535444042
      - from: 6
        to: 5
        weight: -0.0273754090451048
      - from: 5
        to: 7
        weight: -0.29124314679640495
      - from: 7
        to: 5
        weight: -0.7704895849073182
      - from: 6
        to: 7
        weight: 0.93294700631562
      - from: 7
        to: 6
        weight: -0.9970950455105673
      - from: 6
        to: 8
        weight: 0.9697324493608325
      - from: 8
        to: 6
        weight: 0.6743247539371202
      - from: 7
        to: 8
        weight: -0.4051519260088893
      - from: 8
        to: 7
        weight: 0.12477754076100793
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 2106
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.8719043518192001
        w_xy: -0.9617869724163323
        w_out: -0.7687477451068252
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9628718593925598
        w_xy: 0.8738513733130664
        w_out: -0.7613740841920639
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.49025069692574885
        w_xy: -0.27443262253790124
        w_out: 1.8458480286482446
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2693242648149939
        w_xy: -0.48561717715933594
        w_out: -1.849909220966855
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.871258204299269
        w_xy: 0.9614252718424156
        w_out: 0.771180561894972
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9632268271812012
        w_xy: -0.8744914138813418
        w_out: 0.7589359147764505
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.49139901008768655
        w_xy: 0.27569977536174567
        w_out: -1.8448316172272856
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.2680547375518664
        w_xy: 0.4844646026462878
        w_out: 1.850909494015307
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8706105433093806
        w_xy: -0.96106190116857
        w_out: -0.7736120390588682
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.8239623721771138
      - from: 1
        to: 0
        weight: -0.9344589938071076
      - from: 0
        to: 2
        weight: 0.7692453189994017
      - from: 2
        to: 0
        weight: 0.3249497505251693
      - from: 1
        to: 2
        weight: -0.9833674609462429
      - from: 2
        to: 1
        weight: 0.4092828987050657
      - from: 1
        to: 3
        weight: -0.9957772723165119
      - from: 3
        to: 1
        weight: 0.43866275061312276
      - from: 2
        to: 3
        weight: 0.5671873832477312
      - from: 3
        to: 2
        weight: 0.3554548808529883
      - from: 2
        to: 4
        weight: 0.639460341759149
      - from: 4
        to: 2
        weight: -0.9455169367143769
      - from: 3
        to: 4
        weight: 0.18097911597712332
      - from: 4
        to: 3
        weight: -0.9121376200595624
      - from: 3
        to: 5
        weight: 0.09114585692869025
      - from: 5
        to: 3
        weight: 0.8989406453692461
      - from: 4
        to: 5
        weight: -0.8232148225594984
      - from: 5
        to: 4
        weight: 0.9349274812384379
      - from: 4
        to: 6
        weight: -0.7684025140497841
      - from: 6
        to: 4
        weight: -0.32619593625737237
      - from: 5
        to: 6
        weight: 0.9836059903510581
      - from: 6
        to: 5
        weight: -0.41048509069527356
      - from: 5
        to: 7
        weight: 0.9958974020170422
      - from: 7
        to: 5
        weight: -0.43747795215752855
      - from: 6
        to: 7
        weight: -0.5682723755165933
      - from: 7
        to: 6
        weight: -0.35422265196049135
      - from: 6
        to: 8
        weight: -0.6404730917294725
      - from: 8
        to: 6
        weight: 0.94508701239903
      - from: 7
        to: 8
        weight: -0.17968272909743194
      - from: 8
        to: 7
        weight: 0.9115966031370278
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 2131
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8510068300521885
        w_xy: -0.9067285402246106
        w_out: 1.9965458397271745
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3646978558549884
        w_xy: 0.5768965811688771
        w_out: -0.24102859246334624
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.98129492849166
        w_xy: 0.7006325696834195
        w_out: -1.910438514231743
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.01413080921923418
        w_xy: -0.827197162165738
        w_out: 0.9235316486473487
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9863431519265601
        w_xy: -0.4051168610965445
        w_out: 1.580507365969724
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3382397123239558
        w_xy: 0.9719249268911311
        w_out: -1.4881669926062953
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8655072099874757
        w_xy: 0.05789724212264395
        w_out: -1.0488605670805167
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6474416633761679
        w_xy: -0.9926086832114546
        w_out: 1.86287182461771
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6342090495581737
        w_xy: 0.2967116368545631
        w_out: 0.3833506832976651
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9993272944721959
      - from: 1
        to: 0
        weight: -0.7767715436749999
      - from: 0
        to: 2
        weight: -0.8872104814843134
      - from: 2
        to: 0
        weight: 0.3378642291901135
      - from: 1
        to: 2
        weight: 0.14242068581896689
      - from: 2
        to: 1
        weight: 0.7584044545379984
      - from: 1
        to: 3
        weight: 0.6124226032733802
      - from: 3
        to: 1
        weight: 0.8657069845697247
      - from: 2
        to: 3
        weight: 0.9484475866924589
      - from: 3
        to: 2
        weight: 0.5058319901694535
      - from: 2
        to: 4
        weight: 0.6684228600578628
      - from: 4
        to: 2
        weight: -0.6471375495964907
      - from: 3
        to: 4
        weight: -0.481253038561947
      - from: 4
        to: 3
        weight: -0.9391126409750378
      - from: 3
        to: 5
        weight: -0.8512162841033536
      - from: 5
        to: 3
        weight: -0.6345174686126284
      - from: 4
        to: 5
        weight: -0.7765202165261113
      - from: 5
        to: 4
        weight: -0.17033454139432694
      - from: 4
        to: 6
        weight: -0.36432633402663706
      - from: 6
        to: 4
        weight: 0.8738185489085272
      - from: 5
        to: 6
        weight: 0.758664437578294
      - from: 6
        to: 5
        weight: 0.9999645575425165
      - from: 5
        to: 7
        weight: 0.9813716565841509
      - from: 7
        to: 5
        weight: 0.3223462965295696
      - from: 6
        to: 7
        weight: 0.505487784229527
      - from: 7
        to: 6
        weight: -0.18690221944060512
      - from: 6
        to: 8
        weight: 0.013731876324142458
      - from: 8
        to: 6
        weight: -0.988976577231411
      - from: 7
        to: 8
        weight: -0.9392496566420243
      - from: 8
        to: 7
        weight: -0.9331938475586447
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 2149
  body:
    core:
      back:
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.21716819191752612
        w_xy: -0.5503675594387804
        w_out: 1.8414527202309239
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2413974303850657
        w_xy: -0.5709787288820596
        w_out: 1.8214571749324096
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2654770903948074
        w_xy: -0.5912360995398043
        w_out: 1.8003329898023277
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2893922513305597
        w_xy: -0.6111271192226345
        w_out: 1.7780932541392211
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3131280945056232
        w_xy: -0.6306394627453008
        w_out: 1.7547517484765336
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.33666991234498017
        w_xy: -0.6497610395638097
        w_out: 1.7303229360436945
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3600031174986301
        w_xy: -0.668480001267154
        w_out: 1.7048219538041918
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.38311325188043355
        w_xy: -0.6867847489190125
        w_out: 1.6782646030761645
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.40598599562685755
        w_xy: -0.7046639402448638
        w_out: 1.6506673397413465
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9893882771700068
      - from: 1
        to: 0
        weight: -0.8204892917037085
      - from: 0
        to: 2
        weight: 0.4886450872047014
      - from: 2
        to: 0
        weight: -0.8404685546673872
      - from: 1
        to: 2
        weight: 0.9926982372140728
      - from: 2
        to: 1
        weight: -0.8060061082041379
      - from: 1
        to: 3
        weight: 0.46677711964199614
      - from: 3
        to: 1
        weight: -0.8536953661436977
      - from: 2
        to: 3
        weight: 0.9953930860237565
      - from: 3
        to: 2
        weight: -0.7910234945720742
      - from: 2
        to: 4
        weight: 0.44461992032740494
      - from: 4
        to: 2
        weight: -0.8663931975223612
      - from: 3
        to: 4
        weight: 0.9974711537746185
      - from: 4
        to: 3
        weight: -0.77555073456931
      - from: 3
        to: 5
        weight: 0.42218721865190306
      - from: 5
        to: 3
        weight: -0.8785541807741624
      - from: 4
        to: 5
        weight: 0.9989311528217616
      - from: 5
        to: 4
        weight: -0.7595974156698101
      - from: 4
        to: 6
        weight: 0.39949291471755755
      - from: 6
        to: 4
        weight: -0.8901707805201319
      - from: 5
        to: 6
        weight: 0.9997721784977023
      - from: 6
        to: 5
        weight: -0.7431734231189723
      - from: 5
        to: 7
        weight: 0.3765510707245246
      - from: 7
        to: 5
        weight: -0.9012357987007372
      - from: 6
        to: 7
        weight: 0.999993709672935
      - from: 7
        to: 6
        weight: -0.7262889338083763
      - from: 6
        to: 8
        weight: 0.3533759022576104
      - from: 8
        to: 6
        weight: -0.9117423790360574
      - from: 7
        to: 8
        weight: 0.9995956090788422
      - from: 8
        to: 7
        weight: -0.7089544099698188
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 2817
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.45701880263902844
        w_xy: -0.6940297254091802
        w_out: 1.9786591291032947
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.21067167433762968
        w_xy: -0.857015663987978
        w_out: 1.835360758063087
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.05009561193578983
        w_xy: -0.9613401745506054
        w_out: 1.566434714721278
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3074339292218481
        w_xy: -0.9998624018900364
        w_out: 1.1902885806380001
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5437288583102448
        w_xy: -0.9699455577175029
        w_out: 0.7326689906710216
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7428063681350797
        w_xy: -0.8736374048390323
        w_out: 0.2248993146998598
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.891039903776824
        w_xy: -0.7175300908837151
        w_out: -0.2982643797408812
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9782831035690333
        w_xy: -0.5123089257533264
        w_out: -0.8010123277989486
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9985643022323404
        w_xy: -0.272020988295491
        w_out: -1.2489321916320608
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9829366980642136
      - from: 1
        to: 0
        weight: 0.8766676486915307
      - from: 0
        to: 2
        weight: -0.10445457610298302
      - from: 2
        to: 0
        weight: 0.5048165788616562
      - from: 1
        to: 2
        weight: -0.9970075821058981
      - from: 2
        to: 1
        weight: 0.9714504323608244
      - from: 1
        to: 3
        weight: -0.35883927876733995
      - from: 3
        to: 1
        weight: 0.26363720859301315
      - from: 2
        to: 3
        weight: -0.9428348027387642
      - from: 3
        to: 2
        weight: 0.9997389009273653
      - from: 2
        to: 4
        weight: -0.5886619746851318
      - from: 4
        to: 2
        weight: 0.004412269516096858
      - from: 3
        to: 4
        weight: -0.8241264049038963
      - from: 4
        to: 3
        weight: 0.9595967514363368
      - from: 3
        to: 5
        weight: -0.7781916473772332
      - from: 5
        to: 3
        weight: -0.2551146827462056
      - from: 4
        to: 5
        weight: -0.6490077991709226
      - from: 5
        to: 4
        weight: 0.8537716534015314
      - from: 4
        to: 6
        weight: -0.9144552769576124
      - from: 6
        to: 4
        weight: -0.497179420224537
      - from: 5
        to: 6
        weight: -0.42946558965474985
      - from: 6
        to: 5
        weight: 0.6895071749764007
      - from: 5
        to: 7
        weight: -0.9881258237539088
      - from: 7
        to: 5
        weight: -0.7052129771817248
      - from: 6
        to: 7
        weight: -0.1805271090649268
      - from: 7
        to: 6
        weight: 0.4780469716525055
      - from: 6
        to: 8
        weight: -0.9941606500881907
      - from: 8
        to: 6
        weight: -0.8649757707966055
      - from: 7
        to: 8
        weight: 0.08076817952546379
      - from: 8
        to: 7
        weight: 0.23386517502020837
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 3149
  body:
    core:
      back:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.5401097296528202
        w_xy: -0.2402650702932263
        w_out: -1.836939051583222
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6189604435632303
        w_xy: -0.3330061231826901
        w_out: -1.7518426347757694
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6920097781990507
        w_xy: -0.4226259833668141
        w_out: -1.650326584598494
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7585730583110205
        w_xy: -0.5082846637270818
        w_out: -1.533342388526341
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8180264010037044
        w_xy: -0.5891793044069419
        w_out: -1.4019865135429517
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8698125632518194
        w_xy: -0.6645516978395847
        w_out: -1.2574901291982523
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9134461648158007
        w_xy: -0.73369539525969
        w_out: -1.1012075681286981
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9485182376033886
        w_xy: -0.7959623280913866
        w_out: -0.9346036321971466
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9747000588370568
        w_xy: -0.8507688821516053
        w_out: -0.7592398632291384
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.3586426291789153
      - from: 1
        to: 0
        weight: 0.9994219540563816
      - from: 0
        to: 2
        weight: -0.9646716636363795
      - from: 2
        to: 0
        weight: 0.4816718983397956
      - from: 1
        to: 2
        weight: -0.2666952183078807
      - from: 2
        to: 1
        weight: 0.9914508310801823
      - from: 1
        to: 3
        weight: -0.9346748301329185
      - from: 3
        to: 1
        weight: 0.394671726656828
      - from: 2
        to: 3
        weight: -0.17224813216968898
      - from: 3
        to: 2
        weight: 0.9741870588514854
      - from: 2
        to: 4
        weight: -0.8959174962705032
      - from: 4
        to: 2
        weight: 0.3039723842124583
      - from: 3
        to: 4
        weight: -0.0761866024035597
      - from: 4
        to: 3
        weight: 0.9477924468872805
      - from: 3
        to: 5
        weight: -0.8487629259632441
      - from: 5
        to: 3
        weight: 0.21042397587355824
      - from: 4
        to: 5
        weight: 0.020589007528404483
      - from: 5
        to: 4
        weight: 0.9125143860449354
      - from: 4
        to: 6
        weight: -0.793653088564316
      - from: 6
        to: 4
        weight: 0.11490331017119901
      - from: 5
        to: 6
        weight: 0.1171716412487206
      - from: 6
        to: 5
        weight: 0.8686835297824335
      - from: 5
        to: 7
        weight: -0.7311045163850102
      - from: 7
        to: 5
        weight: 0.018305681168289283
      - from: 6
        to: 7
        weight: 0.21265605110323188
      - from: 7
        to: 6
        weight: 0.8167106950166759
      - from: 6
        to: 8
        weight: -0.661703463351681
      - from: 8
        to: 6
        weight: -0.07846352293354858
      - from: 7
        to: 8
        weight: 0.30614728284706366
      - from: 8
        to: 7
        weight: 0.7570830116274265
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 3230
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.07121037585841485
        w_xy: 0.984460389500377
        w_out: 1.2286050906388164
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8699796669789501
        w_xy: 0.3989613335274265
        w_out: -0.6336660428341697
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8923571529451996
        w_xy: -0.5425808826262023
        w_out: -1.9304376117375655
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.11837260067748615
        w_xy: -0.9999102293374983
        w_out: -1.5044379493095057
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7612506470782976
        w_xy: -0.564894458784853
        w_out: 0.2641600973578954
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9615146103667029
        w_xy: 0.3742473795650025
        w_out: 1.7970150081545222
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.30369867551550334
        w_xy: 0.9794014138047616
        w_out: 1.72616838542532
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6251456199469665
        w_xy: 0.7105129152172148
        w_out: 0.11484554281563149
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.996094191202056
        w_xy: -0.1924552357678591
        w_out: -1.5989683598554827
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.8826474913799796
      - from: 1
        to: 0
        weight: -0.8038238087000197
      - from: 0
        to: 2
        weight: 0.7879000266569681
      - from: 2
        to: 0
        weight: 0.9330970740653265
      - from: 1
        to: 2
        weight: 0.09742014266323891
      - from: 2
        to: 1
        weight: 0.05017372461794596
      - from: 1
        to: 3
        weight: 0.9490826029844686
      - from: 3
        to: 1
        weight: 0.8161817259629449
      - from: 2
        to: 3
        weight: -0.7747473993609506
      - from: 3
        to: 2
        weight: 0.8593949601602258
      - from: 2
        to: 4
        weight: 0.263279918230611
      - from: 4
        to: 2
        weight: -0.02911478736228405
      - from: 3
        to: 4
        weight: -0.9555108146459457
      - from: 4
        to: 3
        weight: 0.9016704499745921
      - from: 3
        to: 5
        weight: -0.6574804083331478
      - from: 5
        to: 3
        weight: -0.8484285298540467
      - from: 4
        to: 5
        weight: -0.28355227057351756
      - from: 5
        to: 4
        weight: 0.13927248030339837
      - from: 4
        to: 6
        weight: -0.9914886296989112
      - from: 6
        to: 4
        weight: -0.91058324571569
      - from: 5
        to: 6
        weight: 0.6414554740286662
      - from: 6
        to: 5
        weight: -0.7474157647561404
      - from: 5
        to: 7
        weight: -0.440667381802481
      - from: 7
        to: 5
        weight: -0.16011049829483884
      - from: 6
        to: 7
        weight: 0.994012169129183
      - from: 7
        to: 6
        weight: -0.9670913233986824
      - from: 6
        to: 8
        weight: 0.5034165560350935
      - from: 8
        to: 6
        weight: 0.7332488975311994
      - from: 7
        to: 8
        weight: 0.45948732470883996
      - from: 8
        to: 7
        weight: -0.3237101844865711
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 3273
  body:
    core:
      back:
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
                    attachment:
                      type: brick
                      rotation: 1
                      front:
                        type: brick
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.7410365917348679
        w_xy: 0.9786426446838852
        w_out: -0.9086498123836362
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8564642790929622
        w_xy: -0.47876045895952685
        w_out: -1.4444097742512838
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2476153692905988
        w_xy: -0.7028219517672251
        w_out: 1.7407947761833007
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9991190064340133
        w_xy: 0.8836661568000903
        w_out: 0.4415132058168977
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.32799126551741714
        w_xy: 0.19372934164378183
        w_out: -1.9951567981116152
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8101585849275366
        w_xy: -0.99527637909498
        w_out: 0.7079249322626144
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7947351205816574
        w_xy: 0.3796635010361731
        w_out: 1.5873112008080974
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7410365917348679
      - from: 1
        to: 0
        weight: 0.8564642790929622
      - from: 0
        to: 2
        weight: -0.7410365917348679
      - from: 2
        to: 0
        weight: 0.2476153692905988
      - from: 1
        to: 2
        weight: 0.8564642790929622
      - from: 2
        to: 1
        weight: 0.2476153692905988
      - from: 1
        to: 3
        weight: 0.8564642790929622
      - from: 3
        to: 1
        weight: -0.9991190064340133
      - from: 2
        to: 3
        weight: 0.2476153692905988
      - from: 3
        to: 2
        weight: -0.9991190064340133
      - from: 2
        to: 4
        weight: 0.2476153692905988
      - from: 4
        to: 2
        weight: 0.32799126551741714
      - from: 3
        to: 4
        weight: -0.9991190064340133
      - from: 4
        to: 3
        weight: 0.32799126551741714
      - from: 3
        to: 5
        weight: -0.9991190064340133
      - from: 5
        to: 3
        weight: 0.8101585849275366
      - from: 4
        to: 5
        weight: 0.32799126551741714
      - from: 5
        to: 4
        weight: 0.8101585849275366
      - from: 4
        to: 6
        weight: 0.32799126551741714
      - from: 6
        to: 4
        weight: -0.7947351205816574
      - from: 5
        to: 6
        weight: 0.8101585849275366
      - from: 6
        to: 5
        weight: -0.7947351205816574
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 3465
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.8488439678862608
        w_xy: -0.42645624769602775
        w_out: -1.4941000873445636
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.04934224041743257
        w_xy: -0.583137636732144
        w_out: 1.8881792962606596
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8968160415730015
        w_xy: 0.9934009474535912
        w_out: -0.3416470446805654
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8225704426271009
        w_xy: -0.3826779210649825
        w_out: -1.556019324122806
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.09708725843688736
        w_xy: -0.6213494704166317
        w_out: 1.8544578340431221
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9169617202905407
        w_xy: 0.9867733639933036
        w_out: -0.24694274470618757
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7944116852989144
        w_xy: -0.3380225428751716
        w_out: -1.614372352613172
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.14460976419038432
        w_xy: -0.6581372461882707
        w_out: 1.8164861785312298
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9350058335352917
        w_xy: 0.9778842152077206
        w_out: -0.15167248179732443
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9142968431531033
      - from: 1
        to: 0
        weight: -0.8538782598729626
      - from: 0
        to: 2
        weight: 0.17877279448279243
      - from: 2
        to: 0
        weight: -0.08092585014231123
      - from: 1
        to: 2
        weight: 0.7984204359446493
      - from: 2
        to: 1
        weight: 0.8699218986589544
      - from: 1
        to: 3
        weight: -0.9467206241874156
      - from: 3
        to: 1
        weight: -0.8316888797402475
      - from: 2
        to: 3
        weight: 0.13804745394610085
      - from: 3
        to: 2
        weight: 0.008112906068035825
      - from: 2
        to: 4
        weight: 0.7416586889694914
      - from: 4
        to: 2
        weight: 0.8895198638273273
      - from: 3
        to: 4
        weight: -0.9326345003435114
      - from: 4
        to: 3
        weight: -0.8778095203886715
      - from: 3
        to: 5
        weight: 0.22565678564540562
      - from: 5
        to: 3
        weight: -0.03313023046514789
      - from: 4
        to: 5
        weight: 0.7686890581128358
      - from: 5
        to: 4
        weight: 0.8453210409671513
      - from: 4
        to: 6
        weight: -0.9610492933951075
      - from: 6
        to: 4
        weight: -0.8573096146840503
      - from: 5
        to: 6
        weight: 0.18529088914921885
      - from: 6
        to: 5
        weight: 0.055961892004485966
      - from: 5
        to: 7
        weight: 0.7087054794100076
      - from: 7
        to: 5
        weight: 0.8666335262223757
      - from: 6
        to: 7
        weight: -0.948834671942886
      - from: 7
        to: 6
        weight: -0.8997289475432809
      - from: 6
        to: 8
        weight: 0.2720235987198643
      - from: 8
        to: 6
        weight: 0.014741319697335139
      - from: 7
        to: 8
        weight: 0.7371959378351955
      - from: 8
        to: 7
        weight: 0.8187828095837284
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 3544
  body:
    core:
      front:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.24848793852786605
        w_xy: -0.837327807448119
        w_out: -1.6257232226644487
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2912699297634053
        w_xy: -0.8607860475203631
        w_out: -1.5723724346602947
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3334769084953626
        w_xy: -0.8825449609898396
        w_out: -1.5159175369701468
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.37502555153095574
        w_xy: -0.902561592350227
        w_out: -1.4564699804124488
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.41583383533527424
        w_xy: -0.9207964256332231
        w_out: -1.3941471237834067
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4558211979585958
        w_xy: -0.9372134624192624
        w_out: -1.329072002172327
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.49490869807830495
        w_xy: -0.9517802929040393
        w_out: -1.2613730840710615
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.533019170841439
        w_xy: -0.9644681598805429
        w_out: -1.1911840177570647
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5700773802002054
        w_xy: -0.9752520155102914
        w_out: -1.1186433674507426
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9485878553011128
      - from: 1
        to: 0
        weight: 0.6458003806604882
      - from: 0
        to: 2
        weight: 0.7803487948291642
      - from: 2
        to: 0
        weight: -0.9964349671504932
      - from: 1
        to: 2
        weight: -0.9617112384563526
      - from: 2
        to: 1
        weight: 0.6112475795477125
      - from: 1
        to: 3
        weight: 0.7518004020743306
      - from: 3
        to: 1
        weight: -0.9991989192259159
      - from: 2
        to: 3
        weight: -0.9729360528599293
      - from: 3
        to: 2
        weight: 0.5754880798879558
      - from: 2
        to: 4
        weight: 0.7217678374664614
      - from: 4
        to: 2
        weight: -0.9999902959909134
      - from: 3
        to: 4
        weight: -0.982240138968503
      - from: 4
        to: 3
        weight: 0.5385924765395473
      - from: 3
        to: 5
        weight: 0.6903103899962774
      - from: 5
        to: 3
        weight: -0.998807535143688
      - from: 4
        to: 5
        weight: -0.9896051290574989
      - from: 5
        to: 4
        weight: 0.500633607207601
      - from: 4
        to: 6
        weight: 0.6574901615966571
      - from: 6
        to: 4
        weight: -0.9956529716395728
      - from: 5
        to: 6
        weight: -0.9950164834818745
      - from: 6
        to: 5
        weight: 0.46168640865096316
      - from: 5
        to: 7
        weight: 0.6233719445436703
      - from: 7
        to: 5
        weight: -0.9905328330814638
      - from: 6
        to: 7
        weight: -0.9984635193796624
      - from: 7
        to: 6
        weight: 0.4218277687453222
      - from: 6
        to: 8
        weight: 0.5880230935464705
      - from: 8
        to: 6
        weight: -0.9834572274255565
      - from: 7
        to: 8
        weight: -0.9999394317616097
      - from: 8
        to: 7
        weight: 0.38113637469446754
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 3790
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
                    attachment:
                      type: hinge
                      rotation: 1
      right:
        type: hinge
        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8267458494058921
        w_xy: 0.591467024623527
        w_out: -1.3889767565381135
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9996489980157863
        w_xy: 0.9511287811546282
        w_out: -0.2864407942562488
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7957870913304247
        w_xy: 0.9523126234018858
        w_out: 0.9240539434567766
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.291995141136307
        w_xy: 0.5945723643630278
        w_out: 1.7862752013850585
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.32184900309245196
        w_xy: 0.012739358589149626
        w_out: 1.9752540748781588
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8143891119172373
        w_xy: -0.5738950776396096
        w_out: 1.419764927875234
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.999988125025039
        w_xy: -0.9442299816428132
        w_out: 0.32917014617558404
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8086942667674968
        w_xy: -0.9586871105957423
        w_out: -0.8854879903331596
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9689517111348664
        w_xy: 0.8307945480998771
        w_out: -0.8156156355437127
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.6469962698728124
      - from: 1
        to: 0
        weight: 0.13224818820503212
      - from: 0
        to: 2
        weight: 0.6896584236330214
      - from: 2
        to: 0
        weight: 0.6503347200031704
      - from: 0
        to: 8
        weight: -0.6864919768111117
      - from: 8
        to: 0
        weight: 0.09056118204851932
      - from: 1
        to: 2
        weight: 0.07956030930199846
      - from: 2
        to: 1
        weight: 0.6864753726487464
      - from: 1
        to: 3
        weight: 0.9827915314371176
      - from: 3
        to: 1
        weight: 0.08393213686401949
      - from: 2
        to: 3
        weight: -0.5178617207721856
      - from: 3
        to: 2
        weight: 0.9819718103521416
      - from: 2
        to: 4
        weight: 0.905513118376799
      - from: 4
        to: 2
        weight: -0.5141042459882196
      - from: 3
        to: 4
        weight: -0.9201030421683143
      - from: 4
        to: 3
        weight: 0.9073656778933396
      - from: 3
        to: 5
        weight: 0.48694921331579116
      - from: 5
        to: 3
        weight: -0.9183761024399437
      - from: 4
        to: 5
        weight: -0.9755599679936244
      - from: 5
        to: 4
        weight: 0.4907758286668817
      - from: 4
        to: 6
        weight: -0.11514455837347347
      - from: 6
        to: 4
        weight: -0.9765144423229223
      - from: 5
        to: 6
        weight: -0.6633309300311219
      - from: 6
        to: 5
        weight: -0.11078612836169323
      - from: 5
        to: 7
        weight: -0.6738406514889166
      - from: 7
        to: 5
        weight: -0.6666070795755851
      - from: 6
        to: 7
        weight: -0.10109422434894987
      - from: 7
        to: 6
        weight: -0.6705930875250238
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 3825
  body:
    core:
      left:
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
      back:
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
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.7778029937068117
        w_xy: -0.7292536020721414
        w_out: 1.313649111167568
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3414586662851118
        w_xy: -0.2711005885176581
        w_out: 1.9037483933510484
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.19300696880860754
        w_xy: 0.2649556879570747
        w_out: 1.9467879571024973
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6720102652967508
        w_xy: 0.724874495553568
        w_out: 1.4303999854826919
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9579051931576933
        w_xy: 0.9764939087442314
        w_out: 0.5029733408763098
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.37780386332822186
        w_xy: 0.4451621750539845
        w_out: 1.8225807440418473
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8033439583738506
        w_xy: 0.7571618060575434
        w_out: -1.2495963656689506
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7760578231410082
        w_xy: -0.8205215517421571
        w_out: -1.2030992683826591
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.41861697077663085
        w_xy: -0.3503921357478116
        w_out: 1.8460271257273768
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9089980971913073
      - from: 1
        to: 0
        weight: -0.6897094365528564
      - from: 0
        to: 2
        weight: 0.031312713152186304
      - from: 2
        to: 0
        weight: -0.665568022503057
      - from: 0
        to: 5
        weight: -0.32805027353689103
      - from: 5
        to: 0
        weight: 0.7432921905565667
      - from: 1
        to: 2
        weight: 0.9936479937270454
      - from: 2
        to: 1
        weight: -0.9645629503696574
      - from: 1
        to: 3
        weight: 0.5430054500839671
      - from: 3
        to: 1
        weight: -0.18449735878145432
      - from: 2
        to: 3
        weight: 0.7927639438823834
      - from: 3
        to: 2
        weight: -0.9622403741726072
      - from: 2
        to: 4
        weight: 0.8986605458718446
      - from: 4
        to: 2
        weight: 0.34959032835508175
      - from: 3
        to: 4
        weight: 0.364071838394419
      - from: 4
        to: 3
        weight: -0.6834091217254329
      - from: 5
        to: 6
        weight: -0.48229146822649793
      - from: 6
        to: 5
        weight: -0.8667930012153564
      - from: 5
        to: 7
        weight: -0.5803138791006452
      - from: 7
        to: 5
        weight: 0.6105064272731132
      - from: 6
        to: 7
        weight: -0.7291259616918441
      - from: 7
        to: 6
        weight: 0.6979602594847559
      - from: 6
        to: 8
        weight: -0.6451339152475608
      - from: 8
        to: 6
        weight: 0.615966877933636
      - from: 7
        to: 8
        weight: 0.8437522079498313
      - from: 8
        to: 7
        weight: 0.5207825106473708
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 4019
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.889224686231804
        w_xy: 0.6000816273130462
        w_out: 1.9491310685675347
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9934073229623983
        w_xy: 0.27956890415516544
        w_out: 1.66600886013635
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.969667294082852
        w_xy: -0.07839544230932799
        w_out: 1.1664528922170445
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8203626324396339
        w_xy: -0.42620819864387094
        w_out: 0.5158499938782605
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5648271673413933
        w_xy: -0.7188301922709396
        w_out: -0.2015516068209566
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.23615082353020544
        w_xy: -0.9183690713665948
        w_out: -0.8928537872350648
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.12310527943648564
        w_xy: -0.9989860487790996
        w_out: -1.4685381037494292
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.46642017271496455
        w_xy: -0.9502418310253059
        w_out: -1.8540577583243718
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7493371544652319
        w_xy: -0.7784484284418776
        w_out: -1.9994908493108534
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9389826242278635
      - from: 1
        to: 0
        weight: 0.5888385153351043
      - from: 0
        to: 2
        weight: 0.3818645488743841
      - from: 2
        to: 0
        weight: 0.16286577765048135
      - from: 1
        to: 2
        weight: 0.7564311541218374
      - from: 2
        to: 1
        weight: 0.8359596460561681
      - from: 1
        to: 3
        weight: 0.02998731580645415
      - from: 3
        to: 1
        weight: 0.5002197902463631
      - from: 2
        to: 3
        weight: 0.4759275159598189
      - from: 3
        to: 2
        weight: 0.9760942950032613
      - from: 2
        to: 4
        weight: -0.32577304958078357
      - from: 4
        to: 2
        weight: 0.7743414160783855
      - from: 3
        to: 4
        weight: 0.13379483667922493
      - from: 4
        to: 3
        weight: 0.989832076929455
      - from: 3
        to: 5
        weight: -0.6393482502219847
      - from: 5
        to: 3
        weight: 0.9481916687164751
      - from: 4
        to: 5
        weight: -0.22566326971925252
      - from: 5
        to: 4
        weight: 0.8753940343363537
      - from: 4
        to: 6
        weight: -0.8701326512546452
      - from: 6
        to: 4
        weight: 0.999258217155896
      - from: 5
        to: 6
        weight: -0.555899676463672
      - from: 6
        to: 5
        weight: 0.6475990347951583
      - from: 5
        to: 7
        weight: -0.9882414049576087
      - from: 7
        to: 5
        weight: 0.9209283266670538
      - from: 6
        to: 7
        weight: -0.814151247556195
      - from: 7
        to: 6
        weight: 0.335944820971615
      - from: 6
        to: 8
        weight: -0.9783803142224274
      - from: 8
        to: 6
        weight: 0.7233451301428111
      - from: 7
        to: 8
        weight: -0.9669763429149315
      - from: 8
        to: 7
        weight: -0.01921172564619307
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 4056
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.3075420529121959
        w_xy: -0.7407127076710788
        w_out: 1.6801555975467386
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3744604950289209
        w_xy: -0.7866330573852456
        w_out: 1.5987094928755903
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4394811111590643
        w_xy: -0.8285666243064906
        w_out: 1.5091608714881162
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5022743663674469
        w_xy: -0.866300882376471
        w_out: 1.411963580193232
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5625220143421144
        w_xy: -0.8996445883091789
        w_out: 1.3076102304885238
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6199187103178027
        w_xy: -0.92842875084266
        w_out: 1.196629701925995
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6741735586122812
        w_xy: -0.952507487213886
        w_out: 1.0795844616654993
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7250115869324603
        w_xy: -0.9717587625160641
        w_out: 0.9570677138007087
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7721751399781586
        w_xy: -0.9860850081911533
        w_out: 0.8297003929054312
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9765682154404263
      - from: 1
        to: 0
        weight: 0.6111144258584809
      - from: 0
        to: 2
        weight: 0.6790139374548383
      - from: 2
        to: 0
        weight: -0.9983902659295671
      - from: 1
        to: 2
        weight: -0.9894046862679683
      - from: 2
        to: 1
        weight: 0.5532508252922222
      - from: 1
        to: 3
        weight: 0.6250632501655343
      - from: 3
        to: 1
        weight: -0.999895483683613
      - from: 2
        to: 3
        weight: -0.9972266950901107
      - from: 3
        to: 2
        weight: 0.4925832606035098
      - from: 2
        to: 4
        weight: 0.5679446418400474
      - from: 4
        to: 2
        weight: -0.9963330703844702
      - from: 3
        to: 4
        weight: -0.9999945987086873
      - from: 4
        to: 3
        weight: 0.429419204763024
      - from: 3
        to: 5
        weight: 0.5079475987676817
      - from: 5
        to: 3
        weight: -0.9877210809154275
      - from: 4
        to: 5
        weight: -0.9976943689431946
      - from: 5
        to: 4
        weight: 0.3640787833599317
      - from: 4
        to: 6
        weight: 0.44537619560777747
      - from: 6
        to: 4
        weight: -0.9741031622235667
      - from: 5
        to: 6
        weight: -0.9903376637278659
      - from: 6
        to: 5
        weight: 0.2968931521539455
      - from: 5
        to: 7
        weight: 0.38054755429044007
      - from: 7
        to: 5
        weight: -0.955548332110016
      - from: 6
        to: 7
        weight: -0.9779617680273872
      - from: 7
        to: 6
        weight: 0.22820281872469422
      - from: 6
        to: 8
        weight: 0.3137902367916384
      - from: 8
        to: 6
        weight: -0.9321506294366417
      - from: 7
        to: 8
        weight: -0.960629404870701
      - from: 8
        to: 7
        weight: 0.15835591672456148
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 4068
  body:
    core:
      front:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.5092105467861059
        w_xy: 0.09825976819968577
        w_out: 1.9007589283408701
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9903947918022847
        w_xy: 0.8394306877714588
        w_out: 0.6982499694552331
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7254533972747461
        w_xy: 0.9482065625082864
        w_out: -1.0302938689889911
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.08601690116168949
        w_xy: 0.342639799615128
        w_out: -1.98265362581211
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8326853489401228
        w_xy: -0.5210587120887661
        w_out: -1.4413578052863851
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.952040432735659
        w_xy: -0.9922114753547302
        w_out: 0.18580197896596565
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.35416458738452894
        w_xy: -0.7158699790189589
        w_out: 1.6729856430569858
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5105253420604222
        w_xy: 0.09978063964537562
        w_out: 1.8998057700964681
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.990604962060057
        w_xy: 0.8402603323459227
        w_out: 0.6953847325468608
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.24117870089762833
      - from: 1
        to: 0
        weight: -0.9884741294742712
      - from: 0
        to: 2
        weight: 0.047089393364158454
      - from: 2
        to: 0
        weight: -0.22828795886636177
      - from: 1
        to: 2
        weight: -0.9092157653105553
      - from: 2
        to: 1
        weight: -0.4977528069493697
      - from: 1
        to: 3
        weight: -0.7517484265289166
      - from: 3
        to: 1
        weight: 0.6190224509755977
      - from: 2
        to: 3
        weight: -0.8922843706900289
      - from: 3
        to: 2
        weight: 0.36795648450855034
      - from: 2
        to: 4
        weight: -0.9842476709745503
      - from: 4
        to: 2
        weight: 0.9999849701086458
      - from: 3
        to: 4
        weight: -0.20313998358754262
      - from: 4
        to: 3
        weight: 0.9564614029218597
      - from: 3
        to: 5
        weight: -0.4752522821144933
      - from: 5
        to: 3
        weight: 0.6275969753535231
      - from: 4
        to: 5
        weight: 0.63904231468503
      - from: 5
        to: 4
        weight: 0.8244048019684352
      - from: 4
        to: 6
        weight: 0.3917800389592344
      - from: 6
        to: 4
        weight: -0.21759862954584813
      - from: 5
        to: 6
        weight: 0.9997945209513733
      - from: 6
        to: 5
        weight: 0.07127308510870227
      - from: 5
        to: 7
        weight: 0.9636602302474524
      - from: 7
        to: 5
        weight: -0.8988637311978409
      - from: 6
        to: 7
        weight: 0.6073396904564936
      - from: 7
        to: 6
        weight: -0.7355530540654037
      - from: 6
        to: 8
        weight: 0.8095555803918718
      - from: 8
        to: 6
        weight: -0.9029592012505103
      - from: 7
        to: 8
        weight: -0.24266168482332928
      - from: 8
        to: 7
        weight: -0.9882415933394011
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 4455
  body:
    core:
      left:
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.2776692161125307
        w_xy: -0.9952691764140101
        w_out: 1.2782642838217801
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.24881547138160084
        w_xy: -0.9919185231080176
        w_out: 1.3236930640600661
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2197391509995111
        w_xy: -0.9876805579722887
        w_out: 1.3679377465248777
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.19046626492820917
        w_xy: -0.9825590720405742
        w_out: 1.4109587525318363
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.16102299896571662
        w_xy: -0.9765586466922387
        w_out: 1.4527175980253813
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.1314356913218621
        w_xy: -0.9696846495540283
        w_out: 1.4931769280043314
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.10173080905767146
        w_xy: -0.9619432296985098
        w_out: 1.5323005499374662
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.071934924409492
        w_xy: -0.9533413121434707
        w_out: 1.5700534661392365
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.04207469101903909
        w_xy: -0.9438865916572086
        w_out: 1.606401905076626
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7606775382312556
      - from: 1
        to: 0
        weight: 0.9849665704726837
      - from: 0
        to: 2
        weight: -0.9050567349095959
      - from: 2
        to: 0
        weight: 0.5880121019013687
      - from: 1
        to: 2
        weight: -0.7797498874726827
      - from: 2
        to: 1
        weight: 0.9793599906768308
      - from: 1
        to: 3
        weight: -0.8919333795576307
      - from: 3
        to: 1
        weight: 0.6119382566686153
      - from: 2
        to: 3
        weight: -0.7981247184368803
      - from: 3
        to: 2
        weight: 0.9728773331739353
      - from: 2
        to: 4
        weight: -0.8780121531904757
      - from: 4
        to: 2
        weight: 0.635317007549797
      - from: 3
        to: 4
        weight: -0.8157855940834018
      - from: 4
        to: 3
        weight: 0.9655243969671975
      - from: 3
        to: 5
        weight: -0.8633055089164778
      - from: 5
        to: 3
        weight: 0.6581274412927264
      - from: 4
        to: 5
        weight: -0.8327167160341362
      - from: 5
        to: 4
        weight: 0.9573077595598373
      - from: 4
        to: 6
        weight: -0.8478266024325375
      - from: 6
        to: 4
        weight: 0.6803491530282241
      - from: 5
        to: 6
        weight: -0.8489029387056017
      - from: 6
        to: 5
        weight: 0.9482347710712469
      - from: 5
        to: 7
        weight: -0.831589280255798
      - from: 7
        to: 5
        weight: 0.701962264523108
      - from: 6
        to: 7
        weight: -0.8643297828572962
      - from: 7
        to: 6
        weight: 0.9383135476620077
      - from: 6
        to: 8
        weight: -0.8146080673373667
      - from: 8
        to: 6
        weight: 0.7229474419620895
      - from: 7
        to: 8
        weight: -0.8789834485439695
      - from: 8
        to: 7
        weight: 0.9275529642736509
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 4518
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.12610572030867362
        w_xy: 0.2436061323572108
        w_out: -1.965406536299758
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9061799955470272
        w_xy: -0.8492281642382017
        w_out: -0.9526222041023094
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6793135516561559
        w_xy: -0.7620458169298311
        w_out: 1.3838465082539302
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.4914703588707065
        w_xy: 0.38401185418637085
        w_out: 1.797437505158261
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.97934804010048
        w_xy: 0.9964786736581753
        w_out: -0.28654077528972643
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.10640534800951369
        w_xy: 0.2243218198600083
        w_out: -1.972365887675649
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9143893430365673
        w_xy: -0.8595339296796204
        w_out: -0.917555828813881
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6646248496032864
        w_xy: -0.7490530030071264
        w_out: 1.4122132991251248
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5086469149147365
        w_xy: 0.40224951665553355
        w_out: 1.7796885843901884
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.12610572030867362
      - from: 1
        to: 0
        weight: 0.9061799955470272
      - from: 0
        to: 2
        weight: -0.12610572030867362
      - from: 2
        to: 0
        weight: 0.6793135516561559
      - from: 1
        to: 2
        weight: 0.9061799955470272
      - from: 2
        to: 1
        weight: 0.6793135516561559
      - from: 1
        to: 3
        weight: 0.9061799955470272
      - from: 3
        to: 1
        weight: -0.4914703588707065
      - from: 2
        to: 3
        weight: 0.6793135516561559
      - from: 3
        to: 2
        weight: -0.4914703588707065
      - from: 2
        to: 4
        weight: 0.6793135516561559
      - from: 4
        to: 2
        weight: -0.97934804010048
      - from: 3
        to: 4
        weight: -0.4914703588707065
      - from: 4
        to: 3
        weight: -0.97934804010048
      - from: 3
        to: 5
        weight: -0.4914703588707065
      - from: 5
        to: 3
        weight: -0.10640534800951369
      - from: 4
        to: 5
        weight: -0.97934804010048
      - from: 5
        to: 4
        weight: -0.10640534800951369
      - from: 4
        to: 6
        weight: -0.97934804010048
      - from: 6
        to: 4
        weight: 0.9143893430365673
      - from: 5
        to: 6
        weight: -0.10640534800951369
      - from: 6
        to: 5
        weight: 0.9143893430365673
      - from: 5
        to: 7
        weight: -0.10640534800951369
      - from: 7
        to: 5
        weight: 0.6646248496032864
      - from: 6
        to: 7
        weight: 0.9143893430365673
      - from: 7
        to: 6
        weight: 0.6646248496032864
      - from: 6
        to: 8
        weight: 0.9143893430365673
      - from: 8
        to: 6
        weight: -0.5086469149147365
      - from: 7
        to: 8
        weight: 0.6646248496032864
      - from: 8
        to: 7
        weight: -0.5086469149147365
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 4969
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.6798713467918702
        w_xy: 0.41524893019395087
        w_out: -1.6642124077525011
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5189108432054444
        w_xy: -0.7610609457436716
        w_out: -1.5228838522587427
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9643173846551133
        w_xy: -0.832431907624106
        w_out: 0.8294287766665538
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.00968913287791055
        w_xy: 0.30475527972221106
        w_out: 1.9775433227665706
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9590061920031591
        w_xy: 0.999486485438289
        w_out: 0.2545808759148617
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5353777269272262
        w_xy: 0.24312298183922762
        w_out: -1.837992333578499
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6655336712827039
        w_xy: -0.8662162525973733
        w_out: -1.2620942932100017
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9001964975112771
        w_xy: -0.7179478659407897
        w_out: 1.1461630418724802
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.17208218463864036
        w_xy: 0.472666130195373
        w_out: 1.8903747392149275
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.6798713467918702
      - from: 1
        to: 0
        weight: 0.5189108432054444
      - from: 0
        to: 2
        weight: -0.6798713467918702
      - from: 2
        to: 0
        weight: 0.9643173846551133
      - from: 1
        to: 2
        weight: 0.5189108432054444
      - from: 2
        to: 1
        weight: 0.9643173846551133
      - from: 1
        to: 3
        weight: 0.5189108432054444
      - from: 3
        to: 1
        weight: 0.00968913287791055
      - from: 2
        to: 3
        weight: 0.9643173846551133
      - from: 3
        to: 2
        weight: 0.00968913287791055
      - from: 2
        to: 4
        weight: 0.9643173846551133
      - from: 4
        to: 2
        weight: -0.9590061920031591
      - from: 3
        to: 4
        weight: 0.00968913287791055
      - from: 4
        to: 3
        weight: -0.9590061920031591
      - from: 3
        to: 5
        weight: 0.00968913287791055
      - from: 5
        to: 3
        weight: -0.5353777269272262
      - from: 4
        to: 5
        weight: -0.9590061920031591
      - from: 5
        to: 4
        weight: -0.5353777269272262
      - from: 4
        to: 6
        weight: -0.9590061920031591
      - from: 6
        to: 4
        weight: 0.6655336712827039
      - from: 5
        to: 6
        weight: -0.5353777269272262
      - from: 6
        to: 5
        weight: 0.6655336712827039
      - from: 5
        to: 7
        weight: -0.5353777269272262
      - from: 7
        to: 5
        weight: 0.9001964975112771
      - from: 6
        to: 7
        weight: 0.6655336712827039
      - from: 7
        to: 6
        weight: 0.9001964975112771
      - from: 6
        to: 8
        weight: 0.6655336712827039
      - from: 8
        to: 6
        weight: -0.17208218463864036
      - from: 7
        to: 8
        weight: 0.9001964975112771
      - from: 8
        to: 7
        weight: -0.17208218463864036
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 4990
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8534019429355397
        w_xy: 0.9869152370812794
        w_out: 0.6954300585209869
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.07889040155876194
        w_xy: -0.4487307787140902
        w_out: -1.9263858088004573
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7607918623034461
        w_xy: -0.46014654560922236
        w_out: 1.565969827352929
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9719901237053491
        w_xy: 0.9889005313006339
        w_out: 0.08808115939949565
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3802352075474074
        w_xy: -0.7007317885269871
        w_out: -1.6693690129696956
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5256289373714544
        w_xy: -0.16630581566062785
        w_out: 1.8716046305211889
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9972752695918846
        w_xy: 0.8959595309849206
        w_out: -0.5277228045293203
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6450805697984943
        w_xy: -0.8854683262899892
        w_out: -1.2521065608802058
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.24000996984896136
        w_xy: 0.1434989008979551
        w_out: 1.9975808261888734
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7890908634967214
      - from: 1
        to: 0
        weight: 0.19094247034769973
      - from: 0
        to: 2
        weight: -0.7146879371357784
      - from: 2
        to: 0
        weight: 0.5957771419149828
      - from: 1
        to: 2
        weight: -0.03417061295871714
      - from: 2
        to: 1
        weight: 0.6826497769904122
      - from: 1
        to: 3
        weight: -0.14679461241092634
      - from: 3
        to: 1
        weight: -0.999940143104652
      - from: 2
        to: 3
        weight: 0.8292040224974105
      - from: 3
        to: 2
        weight: -0.992310566357111
      - from: 2
        to: 4
        weight: 0.8870113202485743
      - from: 4
        to: 2
        weight: 0.5780606818310691
      - from: 3
        to: 4
        weight: -0.9392386975103438
      - from: 4
        to: 3
        weight: 0.48223162488659765
      - from: 3
        to: 5
        weight: -0.894475152563124
      - from: 5
        to: 3
        weight: 0.32135003205364787
      - from: 4
        to: 5
        weight: 0.27337588317623546
      - from: 5
        to: 4
        weight: 0.4262149605332701
      - from: 4
        to: 6
        weight: 0.16302029786371922
      - from: 6
        to: 4
        weight: -0.9552960842576532
      - from: 5
        to: 6
        weight: 0.6183205365733225
      - from: 6
        to: 5
        weight: -0.9825688152378225
      - from: 5
        to: 7
        weight: 0.7031043060276093
      - from: 7
        to: 5
        weight: 0.8000797698307723
      - from: 6
        to: 7
        weight: -0.9992273634210467
      - from: 7
        to: 6
        weight: 0.7272305208917033
      - from: 6
        to: 8
        weight: -0.9884001309919401
      - from: 8
        to: 6
        weight: 0.01607596961614825
      - from: 7
        to: 8
        weight: 0.5546805493355865
      - from: 8
        to: 7
        weight: 0.1288670232937808
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5036
  body:
    core:
      back:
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.6132157845635341
        w_xy: 0.6773614280139431
        w_out: 1.9982343808458614
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5260706555004784
        w_xy: 0.7514926417565442
        w_out: 1.978084596106664
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4330032330625166
        w_xy: 0.8171638514159842
        w_out: 1.9356663248513712
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3350612331288019
        w_xy: 0.8736357567370183
        w_out: 1.871457095039781
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.23334724762547077
        w_xy: 0.92027261955928
        w_out: 1.7861797485417916
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.12900633198601408
        w_xy: 0.9565494207036325
        w_out: 1.680794303672269
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.02321311457444254
        w_xy: 0.9820577704284434
        w_out: 1.5564871476882058
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.08284142681180377
        w_xy: 0.9965105059182237
        w_out: 1.4146576809147102
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.18796337249432557
        w_xy: 0.9997449240479356
        w_out: 1.2569025628549435
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.7681372755481118
      - from: 1
        to: 0
        weight: -0.8682018578044767
      - from: 0
        to: 2
        weight: -0.6665817469903845
      - from: 2
        to: 0
        weight: -0.36937224284442954
      - from: 1
        to: 2
        weight: 0.8316533556955608
      - from: 2
        to: 1
        weight: -0.915889702795989
      - from: 1
        to: 3
        weight: -0.5838493666046156
      - from: 3
        to: 1
        weight: -0.2688334854273784
      - from: 2
        to: 3
        weight: 0.885807014451213
      - from: 3
        to: 2
        weight: -0.9532668272363752
      - from: 2
        to: 4
        weight: -0.4945442431858871
      - from: 4
        to: 2
        weight: -0.16526830797900052
      - from: 3
        to: 4
        weight: 0.9299886115488382
      - from: 4
        to: 3
        weight: -0.9799124543837056
      - from: 3
        to: 5
        weight: -0.39967173815331086
      - from: 5
        to: 3
        weight: -0.059842605912509644
      - from: 4
        to: 5
        weight: 0.9637007682104185
      - from: 5
        to: 4
        weight: -0.9955266184073928
      - from: 4
        to: 6
        weight: -0.3002998882851056
      - from: 6
        to: 4
        weight: 0.04625678031565684
      - from: 5
        to: 6
        weight: 0.9865639664378228
      - from: 6
        to: 5
        weight: -0.9999335412837337
      - from: 5
        to: 7
        weight: -0.19754738218701878
      - from: 7
        to: 5
        weight: 0.1518354261817767
      - from: 6
        to: 7
        weight: 0.9983208214748871
      - from: 7
        to: 6
        weight: -0.9930836116347099
      - from: 6
        to: 8
        weight: -0.09257096654270557
      - from: 8
        to: 6
        weight: 0.2557047694491838
      - from: 7
        to: 8
        weight: 0.9988389793422213
      - from: 8
        to: 7
        weight: -0.9750539432330726
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5256
  body:
    core:
      back:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.010540322910216154
        w_xy: 0.10268561528549472
        w_out: -1.9967855487912922
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6699596936912331
        w_xy: -0.5986607351273753
        w_out: -1.54504615954071
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9957758683233988
        w_xy: -0.983069676363817
        w_out: -0.27534277477497987
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7944176262808562
        w_xy: -0.8470309951244572
        w_out: 1.1401300258754636
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.17248617890863302
        w_xy: -0.2625650272187034
        w_out: 1.9520057717627615
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5407613001562513
        w_xy: 0.4609056800730865
        w_out: 1.7304687419344569
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9677239514414534
        w_xy: 0.9403679806902969
        w_out: 0.5928030142505837
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8823631714888066
        w_xy: 0.921989394166246
        w_out: -0.8586989823988536
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.329869872038522
        w_xy: 0.41549974117477195
        w_out: -1.8555965348700325
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.990513403748725
      - from: 1
        to: 0
        weight: -0.6513255319528803
      - from: 0
        to: 2
        weight: 0.2620676924301978
      - from: 2
        to: 0
        weight: -0.9867972808942662
      - from: 1
        to: 2
        weight: 0.8214526587548081
      - from: 2
        to: 1
        weight: 0.035357628127142014
      - from: 1
        to: 3
        weight: -0.4613629945856777
      - from: 3
        to: 1
        weight: -0.6158185762582918
      - from: 2
        to: 3
        weight: 0.21750607249815362
      - from: 3
        to: 2
        weight: 0.7033220809399244
      - from: 2
        to: 4
        weight: -0.940543167722851
      - from: 4
        to: 2
        weight: 0.08118108253378363
      - from: 3
        to: 4
        weight: -0.5015905596071535
      - from: 4
        to: 3
        weight: 0.9989402864207414
      - from: 3
        to: 5
        weight: -0.9217897078262041
      - from: 5
        to: 3
        weight: 0.7352026061940783
      - from: 4
        to: 5
        weight: -0.9551397737823
      - from: 5
        to: 4
        weight: 0.7657087983722398
      - from: 4
        to: 6
        weight: -0.41503089755064176
      - from: 6
        to: 4
        weight: 0.999999990781128
      - from: 5
        to: 6
        weight: -0.9030277552401997
      - from: 6
        to: 5
        weight: 0.12710286616872107
      - from: 5
        to: 7
        weight: 0.311449717880357
      - from: 7
        to: 5
        weight: 0.735386662993348
      - from: 6
        to: 7
        weight: -0.3728431650948524
      - from: 7
        to: 6
        weight: -0.5787926855783969
      - from: 6
        to: 8
        weight: 0.8730455147793256
      - from: 8
        to: 6
        weight: 0.08145175449020514
      - from: 7
        to: 8
        weight: 0.35472859250713396
      - from: 8
        to: 7
        weight: -0.9782691865112776
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5261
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
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9096479789708988
        w_xy: -0.8936052543005691
        w_out: -0.8643826053881407
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.978825496252638
        w_xy: -0.9705542334292488
        w_out: -0.4456559503482623
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9998711484994584
        w_xy: -0.9997780709966091
        w_out: -0.005015019335503301
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9717500561568385
        w_xy: -0.9798397408820803
        w_out: 0.4358725156273232
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8958450199655147
        w_xy: -0.9117196721997058
        w_out: 0.8553268562414917
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7758885243891813
        w_xy: -0.7987675385782803
        w_out: 1.2327221404018118
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6177791998550669
        w_xy: -0.6465375443899694
        w_out: 1.549500679376671
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.42929176892441706
        w_xy: -0.46251530741096347
        w_out: 1.790085496532066
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2196947392332349
        w_xy: -0.25574976793512233
        w_out: 1.94264629525935
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.16052844370229213
      - from: 1
        to: 0
        weight: 0.7143817221279227
      - from: 0
        to: 2
        weight: -0.7311347592789073
      - from: 2
        to: 0
        weight: -0.39647737481791934
      - from: 1
        to: 2
        weight: 0.37410631664433047
      - from: 2
        to: 1
        weight: 0.5426033074518337
      - from: 1
        to: 3
        weight: -0.562806244143377
      - from: 3
        to: 1
        weight: -0.5890505923384505
      - from: 2
        to: 3
        weight: 0.5692882295195627
      - from: 3
        to: 2
        weight: 0.34414341659663367
      - from: 2
        to: 4
        weight: -0.36680281219414784
      - from: 4
        to: 2
        weight: -0.7526583775958081
      - from: 3
        to: 4
        weight: 0.7364764863916502
      - from: 4
        to: 3
        weight: 0.1287609337741213
      - from: 3
        to: 5
        weight: -0.1527625559912118
      - from: 5
        to: 3
        weight: -0.8792556317763461
      - from: 4
        to: 5
        weight: 0.8674499256275965
      - from: 5
        to: 4
        weight: -0.09295312082488706
      - from: 4
        to: 6
        weight: 0.06878950569238208
      - from: 6
        to: 4
        weight: -0.962617177894648
      - from: 5
        to: 6
        weight: 0.9557681797414737
      - from: 6
        to: 5
        weight: -0.3100963841201865
      - from: 5
        to: 7
        weight: 0.28695897546712357
      - from: 7
        to: 5
        weight: -0.9986438719232764
      - from: 6
        to: 7
        weight: 0.9970883681039929
      - from: 7
        to: 6
        weight: -0.5119912529208288
      - from: 6
        to: 8
        weight: 0.49101778840811766
      - from: 8
        to: 6
        weight: -0.9855641703324822
      - from: 7
        to: 8
        weight: 0.9893786497617911
      - from: 8
        to: 7
        weight: -0.6887099345675927
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5269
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.3829419131386914
        w_xy: 0.559446229352358
        w_out: 1.7615043236304262
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.09946713740669384
        w_xy: 0.10093460541287
        w_out: 1.999999456174209
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5582231334129083
        w_xy: -0.3815790335535389
        w_out: 1.7628993574831942
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8842349632162099
        w_xy: -0.7733540634983275
        w_out: 1.1065858810197071
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.999977769946299
        w_xy: -0.9812272911099154
        w_out: 0.18712884902172916
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8779281826539365
        w_xy: -0.9557669450704385
        w_out: -0.7768269891866418
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.547109310076089
        w_xy: -0.7030274366071495
        w_out: -1.5560551713893584
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.0861891127038416
        w_xy: -0.2831096345471366
        w_out: -1.9652570434516334
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.39522665573456894
        w_xy: 0.2041309818724412
        w_out: -1.9071253494317904
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.8673263120433056
      - from: 1
        to: 0
        weight: -0.6863499581855439
      - from: 0
        to: 2
        weight: -0.990788559906858
      - from: 2
        to: 0
        weight: 0.9443777258691551
      - from: 1
        to: 2
        weight: 0.5288071328096179
      - from: 2
        to: 1
        weight: -0.9486906546266897
      - from: 1
        to: 3
        weight: -0.9370278831345896
      - from: 3
        to: 1
        weight: 0.676563956291054
      - from: 2
        to: 3
        weight: 0.06453884407952554
      - from: 3
        to: 2
        weight: -0.9854349140965193
      - from: 2
        to: 4
        weight: -0.6604441493974356
      - from: 4
        to: 2
        weight: 0.2478648473474678
      - from: 3
        to: 4
        weight: -0.41507663206047996
      - from: 4
        to: 3
        weight: -0.7878450369295864
      - from: 3
        to: 5
        weight: -0.22680832898062184
      - from: 5
        to: 3
        weight: -0.23977594731772042
      - from: 4
        to: 5
        weight: -0.7959878479590415
      - from: 5
        to: 4
        weight: -0.4029074375625357
      - from: 4
        to: 6
        weight: 0.2607619859354349
      - from: 6
        to: 4
        weight: -0.6703985779243794
      - from: 5
        to: 6
        weight: -0.9876150000837397
      - from: 6
        to: 5
        weight: 0.07784061582350232
      - from: 5
        to: 7
        weight: 0.6863237054914502
      - from: 7
        to: 5
        weight: -0.9416019818391806
      - from: 6
        to: 7
        weight: -0.9443895961811093
      - from: 7
        to: 6
        weight: 0.540078351335325
      - from: 6
        to: 8
        weight: 0.9486792399620356
      - from: 8
        to: 6
        weight: -0.9888946187277834
      - from: 7
        to: 8
        weight: -0.6765905370282603
      - from: 8
        to: 7
        weight: 0.8738867077314277
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5489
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
      back:
        type: brick
        rotation: 1
      right:
        type: brick
        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.03976375050354079
        w_xy: 0.7739715014710996
        w_out: 1.8240041847955077
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.15371412303926343
        w_xy: 0.8815754863622777
        w_out: 1.6315161097303867
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.34141899234155054
        w_xy: 0.9560703533631948
        w_out: 1.377753577681643
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5163012709045537
        w_xy: 0.9946583167233312
        w_out: 1.0722470868535738
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6717929471768664
        w_xy: 0.9958901376108444
        w_out: 0.7264704708288413
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8020542577799802
        w_xy: 0.9597195528257983
        w_out: 0.35340997856825496
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9021930100928197
        w_xy: 0.8875050122960038
        w_out: -0.032923447008898085
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9992745039308546
      - from: 1
        to: 0
        weight: -0.9970785453089842
      - from: 0
        to: 2
        weight: 0.11570290158673611
      - from: 2
        to: 0
        weight: 0.19149914395438936
      - from: 1
        to: 2
        weight: 0.9731637751493317
      - from: 2
        to: 1
        weight: -0.9636219736659432
      - from: 1
        to: 3
        weight: 0.30511848036335554
      - from: 3
        to: 1
        weight: 0.37721708360511585
      - from: 2
        to: 3
        weight: 0.9105041692082306
      - from: 3
        to: 2
        weight: -0.8939748839999895
      - from: 2
        to: 4
        weight: 0.48307479797275005
      - from: 4
        to: 2
        weight: 0.5487679722380777
      - from: 3
        to: 4
        weight: 0.8136489778133147
      - from: 4
        to: 3
        weight: -0.7907529952576431
      - from: 3
        to: 5
        weight: 0.642888391920567
      - from: 5
        to: 3
        weight: 0.6997089145098941
      - from: 4
        to: 5
        weight: 0.6862357680246798
      - from: 5
        to: 4
        weight: -0.6578329870155168
      - from: 4
        to: 6
        weight: 0.7785571816086693
      - from: 6
        to: 4
        weight: 0.8243710578611869
      - from: 5
        to: 6
        weight: 0.5330497670281147
      - from: 6
        to: 5
        weight: -0.5002069039605902
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5495
  body:
    core:
      front:
        type: hinge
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.6039203845080746
        w_xy: 0.9622090884441523
        w_out: 1.1277827025157257
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.40905801939080755
        w_xy: 0.8762445150068556
        w_out: 1.4705594756867366
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.19320966311033563
        w_xy: 0.7453257815799186
        w_out: 1.7378918211756127
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.032550969889994286
        w_xy: 0.5761694399788703
        w_out: 1.916064730416029
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.25664163351169555
        w_xy: 0.37745375421947525
        w_out: 1.9959373604918402
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4675657564529153
        w_xy: 0.1593734776805981
        w_out: 1.9734119887585928
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6545022532677712
        w_xy: -0.06688317051146188
        w_out: 1.849644239185829
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8078606808301777
        w_xy: -0.2897084970846206
        w_out: 1.6309837951331168
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.919773258891209
        w_xy: -0.49767084659458105
        w_out: 1.3286486401849522
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9906669907454521
      - from: 1
        to: 0
        weight: -0.3562336816212381
      - from: 0
        to: 2
        weight: -0.7967336499309908
      - from: 2
        to: 0
        weight: 0.9812568251442948
      - from: 1
        to: 2
        weight: 0.9345801598341211
      - from: 2
        to: 1
        weight: -0.5573769763140173
      - from: 1
        to: 3
        weight: -0.9122976769298718
      - from: 3
        to: 1
        weight: 0.9994531874662662
      - from: 2
        to: 3
        weight: 0.8305463628547661
      - from: 3
        to: 2
        weight: -0.7299250406360079
      - from: 2
        to: 4
        weight: -0.9810579008526663
      - from: 4
        to: 2
        weight: 0.9663743888918948
      - from: 3
        to: 4
        weight: 0.6839028679712886
      - from: 4
        to: 3
        weight: -0.8650256042943969
      - from: 3
        to: 5
        weight: -0.9994867012073646
      - from: 5
        to: 3
        weight: 0.8837174781078323
      - from: 4
        to: 5
        weight: 0.5021729578034697
      - from: 5
        to: 4
        weight: -0.9557475741418096
      - from: 4
        to: 6
        weight: -0.9666386213030842
      - from: 6
        to: 4
        weight: 0.7557230203079233
      - from: 5
        to: 6
        weight: 0.29467996084772596
      - from: 6
        to: 5
        weight: -0.9974366215322479
      - from: 5
        to: 7
        weight: -0.8841988732171397
      - from: 7
        to: 5
        weight: 0.5889575425690045
      - from: 6
        to: 7
        weight: 0.07206893475876924
      - from: 7
        to: 6
        weight: -0.9879539643402767
      - from: 6
        to: 8
        weight: -0.7563968809989712
      - from: 8
        to: 6
        weight: 0.3919766499061545
      - from: 7
        to: 8
        weight: -0.15423945932273153
      - from: 8
        to: 7
        weight: -0.9277860933584028
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5532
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.3635881717455291
        w_xy: 0.438162474045593
        w_out: -1.8319740623970715
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9473709830538593
        w_xy: -0.970273414234202
        w_out: 0.5626155202820576
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8541253511393039
        w_xy: 0.8089889360598772
        w_out: 1.10881012821797
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.15048825997296394
        w_xy: -0.06956925028228211
        w_out: -1.9878365916413137
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6606936411941966
        w_xy: -0.7195673489930937
        w_out: 1.4462770997273522
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.999717965924864
        w_xy: 0.9944729122782985
        w_out: 0.12884870444682833
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6243046413723901
        w_xy: -0.5586891472322082
        w_out: -1.6118941733106353
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.19726125382636403
        w_xy: -0.2763557840962335
        w_out: 1.943016876629384
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8778565240269217
        w_xy: 0.9139060384405968
        w_out: -0.8855835499758702
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.3635881717455291
      - from: 1
        to: 0
        weight: 0.9473709830538593
      - from: 0
        to: 2
        weight: -0.3635881717455291
      - from: 2
        to: 0
        weight: -0.8541253511393039
      - from: 1
        to: 2
        weight: 0.9473709830538593
      - from: 2
        to: 1
        weight: -0.8541253511393039
      - from: 1
        to: 3
        weight: 0.9473709830538593
      - from: 3
        to: 1
        weight: 0.15048825997296394
      - from: 2
        to: 3
        weight: -0.8541253511393039
      - from: 3
        to: 2
        weight: 0.15048825997296394
      - from: 2
        to: 4
        weight: -0.8541253511393039
      - from: 4
        to: 2
        weight: 0.6606936411941966
      - from: 3
        to: 4
        weight: 0.15048825997296394
      - from: 4
        to: 3
        weight: 0.6606936411941966
      - from: 3
        to: 5
        weight: 0.15048825997296394
      - from: 5
        to: 3
        weight: -0.999717965924864
      - from: 4
        to: 5
        weight: 0.6606936411941966
      - from: 5
        to: 4
        weight: -0.999717965924864
      - from: 4
        to: 6
        weight: 0.6606936411941966
      - from: 6
        to: 4
        weight: 0.6243046413723901
      - from: 5
        to: 6
        weight: -0.999717965924864
      - from: 6
        to: 5
        weight: 0.6243046413723901
      - from: 5
        to: 7
        weight: -0.999717965924864
      - from: 7
        to: 5
        weight: 0.19726125382636403
      - from: 6
        to: 7
        weight: 0.6243046413723901
      - from: 7
        to: 6
        weight: 0.19726125382636403
      - from: 6
        to: 8
        weight: 0.6243046413723901
      - from: 8
        to: 6
        weight: -0.8778565240269217
      - from: 7
        to: 8
        weight: 0.19726125382636403
      - from: 8
        to: 7
        weight: -0.8778565240269217
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5644
  body:
    core:
      left:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.2776692161125307
        w_xy: -0.9952691764140101
        w_out: 1.2782642838217801
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.24881547138160084
        w_xy: -0.9919185231080176
        w_out: 1.3236930640600661
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2197391509995111
        w_xy: -0.9876805579722887
        w_out: 1.3679377465248777
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.19046626492820917
        w_xy: -0.9825590720405742
        w_out: 1.4109587525318363
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.16102299896571662
        w_xy: -0.9765586466922387
        w_out: 1.4527175980253813
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.1314356913218621
        w_xy: -0.9696846495540283
        w_out: 1.4931769280043314
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.10173080905767146
        w_xy: -0.9619432296985098
        w_out: 1.5323005499374662
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.071934924409492
        w_xy: -0.9533413121434707
        w_out: 1.5700534661392365
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.04207469101903909
        w_xy: -0.9438865916572086
        w_out: 1.606401905076626
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7606775382312556
      - from: 1
        to: 0
        weight: 0.9849665704726837
      - from: 0
        to: 2
        weight: -0.9050567349095959
      - from: 2
        to: 0
        weight: 0.5880121019013687
      - from: 1
        to: 2
        weight: -0.7797498874726827
      - from: 2
        to: 1
        weight: 0.9793599906768308
      - from: 1
        to: 3
        weight: -0.8919333795576307
      - from: 3
        to: 1
        weight: 0.6119382566686153
      - from: 2
        to: 3
        weight: -0.7981247184368803
      - from: 3
        to: 2
        weight: 0.9728773331739353
      - from: 2
        to: 4
        weight: -0.8780121531904757
      - from: 4
        to: 2
        weight: 0.635317007549797
      - from: 3
        to: 4
        weight: -0.8157855940834018
      - from: 4
        to: 3
        weight: 0.9655243969671975
      - from: 3
        to: 5
        weight: -0.8633055089164778
      - from: 5
        to: 3
        weight: 0.6581274412927264
      - from: 4
        to: 5
        weight: -0.8327167160341362
      - from: 5
        to: 4
        weight: 0.9573077595598373
      - from: 4
        to: 6
        weight: -0.8478266024325375
      - from: 6
        to: 4
        weight: 0.6803491530282241
      - from: 5
        to: 6
        weight: -0.8489029387056017
      - from: 6
        to: 5
        weight: 0.9482347710712469
      - from: 5
        to: 7
        weight: -0.831589280255798
      - from: 7
        to: 5
        weight: 0.701962264523108
      - from: 6
        to: 7
        weight: -0.8643297828572962
      - from: 7
        to: 6
        weight: 0.9383135476620077
      - from: 6
        to: 8
        weight: -0.8146080673373667
      - from: 8
        to: 6
        weight: 0.7229474419620895
      - from: 7
        to: 8
        weight: -0.8789834485439695
      - from: 8
        to: 7
        weight: 0.9275529642736509
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5750
  body:
    core:
      front:
        type: hinge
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.30610964270677404
        w_xy: -0.2950023356890328
        w_out: 1.9999660936769148
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3718409758397716
        w_xy: -0.22755917494142128
        w_out: 1.9942706537081696
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.435756873642162
        w_xy: -0.1590050043997457
        w_out: 1.9788386068596724
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.49754528019058725
        w_xy: -0.08967452537813791
        w_out: 1.9537452968533175
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.556904526590121
        w_xy: -0.01990622935355083
        w_out: 1.9191132364956736
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6135448038091779
        w_xy: 0.0499592546476594
        w_out: 1.8751115095349824
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6671895776111351
        w_xy: 0.11958082309929048
        w_out: 1.8219549451453334
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7175769386745614
        w_xy: 0.1886185633414903
        w_out: 1.7599030690684194
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7644608813103744
        w_xy: 0.2567354131328053
        w_out: 1.6892588365337071
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9383612601589226
      - from: 1
        to: 0
        weight: 0.9430353548566486
      - from: 0
        to: 2
        weight: 0.3845977329475005
      - from: 2
        to: 0
        weight: 0.35901360556062534
      - from: 1
        to: 2
        weight: -0.9119331671320946
      - from: 2
        to: 1
        weight: 0.9175011078093244
      - from: 1
        to: 3
        weight: 0.4481185202721291
      - from: 3
        to: 1
        weight: 0.42331247611378914
      - from: 2
        to: 3
        weight: -0.8810527522840224
      - from: 3
        to: 2
        weight: 0.8874873546418729
      - from: 2
        to: 4
        weight: 0.5094514632039658
      - from: 4
        to: 2
        weight: 0.48554461256566567
      - from: 3
        to: 4
        weight: -0.8458707827430794
      - from: 4
        to: 3
        weight: 0.8531406311893543
      - from: 3
        to: 5
        weight: 0.5682971165533636
      - from: 5
        to: 3
        weight: 0.5454061796034345
      - from: 4
        to: 5
        weight: -0.8065590270733963
      - from: 5
        to: 4
        weight: 0.8146286281026056
      - from: 4
        to: 6
        weight: 0.6243681787987465
      - from: 6
        to: 4
        weight: 0.6026049157206806
      - from: 5
        to: 6
        weight: -0.7633094166509865
      - from: 6
        to: 5
        weight: 0.7721393721339181
      - from: 5
        to: 7
        weight: 0.6773908947758407
      - from: 7
        to: 5
        weight: 0.656861560122708
      - from: 6
        to: 7
        weight: -0.7163331085991832
      - from: 7
        to: 6
        weight: 0.7258803081359809
      - from: 6
        to: 8
        weight: 0.7271063922296653
      - from: 8
        to: 6
        weight: 0.7079112161586164
      - from: 7
        to: 8
        weight: -0.6658594548584121
      - from: 8
        to: 7
        weight: 0.6760772862560324
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5765
  body:
    core:
      left:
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.03484571562646535
        w_xy: 0.2665792287917786
        w_out: 1.976835119111965
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.30315052646829244
        w_xy: -0.07294288392456676
        w_out: 1.9638184665321354
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6058603310222846
        w_xy: -0.40397451322452715
        w_out: 1.7222151825253738
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8380485601130672
        w_xy: -0.6879838872936379
        w_out: 1.280147663216367
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9726887211959553
        w_xy: -0.8919125808148326
        w_out: 0.6890721540902417
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9941088255402053
        w_xy: -0.9920234847336156
        w_out: 0.017789291179662523
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8998155930487458
        w_xy: -0.9766637835347574
        w_out: -0.6555642285739671
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7007846677278379
        w_xy: -0.8476213320615678
        w_out: -1.2526106857107873
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.420183062997633
        w_xy: -0.6199165508855149
        w_out: -1.703854431438321
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.7502990102257289
      - from: 1
        to: 0
        weight: -0.9008217879187587
      - from: 0
        to: 2
        weight: -0.995827805804629
      - from: 2
        to: 0
        weight: 0.7600713218175831
      - from: 1
        to: 2
        weight: 0.4843888506758262
      - from: 2
        to: 1
        weight: -0.9943567442566373
      - from: 1
        to: 3
        weight: -0.9685475957218093
      - from: 3
        to: 1
        weight: 0.4973773718298148
      - from: 2
        to: 3
        weight: 0.162096282281242
      - from: 3
        to: 2
        weight: -0.9721495062522589
      - from: 2
        to: 4
        weight: -0.8285293520295685
      - from: 4
        to: 2
        weight: 0.1767891612919211
      - from: 3
        to: 4
        weight: -0.17906414165343534
      - from: 4
        to: 3
        weight: -0.8367849756239991
      - from: 3
        to: 5
        weight: -0.5920710672406478
      - from: 5
        to: 3
        weight: -0.1643771421508002
      - from: 4
        to: 5
        weight: -0.4993816670985225
      - from: 5
        to: 4
        weight: -0.6040194570396933
      - from: 4
        to: 6
        weight: -0.28669626438634677
      - from: 6
        to: 4
        weight: -0.48641010009942864
      - from: 5
        to: 6
        weight: -0.7615716339001702
      - from: 6
        to: 5
        weight: -0.30094663900074686
      - from: 5
        to: 7
        weight: 0.05204971530309498
      - from: 7
        to: 5
        weight: -0.7518253776623006
      - from: 6
        to: 7
        weight: -0.9351153753249081
      - from: 7
        to: 6
        weight: 0.03715608614051914
      - from: 6
        to: 8
        weight: 0.38473715684828785
      - from: 8
        to: 6
        weight: -0.9297288849521357
      - from: 7
        to: 8
        weight: -0.9998125623028306
      - from: 8
        to: 7
        weight: 0.370933877632053
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5812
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.911889380874992
        w_xy: 0.7531756727596377
        w_out: 1.0799814038757976
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7021073389968343
        w_xy: -0.8787993984316181
        w_out: 1.202316678679014
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4232443506285966
        w_xy: -0.14155842454701179
        w_out: -1.9167566904840774
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9966723392858556
        w_xy: 0.9773196912735063
        w_out: 0.1316867976766105
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2704088250694842
        w_xy: -0.5386259056510998
        w_out: 1.8251067451556637
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8084761459605413
        w_xy: -0.6024526911159129
        w_out: -1.4019047417928598
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8330832608058112
        w_xy: 0.9579143778282653
        w_out: -0.8494243289389238
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.22867591804117934
        w_xy: -0.06422614006699418
        w_out: 1.9930778485993335
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9922346393507347
        w_xy: -0.9132149673357237
        w_out: -0.5376963170348864
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.908135743419148
      - from: 1
        to: 0
        weight: 0.695631172700241
      - from: 0
        to: 2
        weight: -0.9043076533068589
      - from: 2
        to: 0
        weight: 0.43958115791008273
      - from: 1
        to: 2
        weight: 0.7085259436823172
      - from: 2
        to: 1
        weight: 0.4314304394791349
      - from: 1
        to: 3
        weight: 0.7148864605334104
      - from: 3
        to: 1
        weight: -0.9950328894899075
      - from: 2
        to: 3
        weight: 0.4150235624872763
      - from: 3
        to: 2
        weight: -0.995893438082213
      - from: 2
        to: 4
        weight: 0.40676874902877347
      - from: 4
        to: 2
        weight: 0.2529310113483364
      - from: 3
        to: 4
        weight: -0.9973695292433514
      - from: 4
        to: 3
        weight: 0.26168064502993016
      - from: 3
        to: 5
        weight: -0.997984950796236
      - from: 5
        to: 3
        weight: 0.8190007148837446
      - from: 4
        to: 5
        weight: 0.2791148358953495
      - from: 5
        to: 4
        weight: 0.8137717885802371
      - from: 4
        to: 6
        weight: 0.28779796375340444
      - from: 6
        to: 4
        weight: -0.822930222107179
      - from: 5
        to: 6
        weight: 0.803114221182946
      - from: 6
        to: 5
        weight: -0.8280406845256092
      - from: 5
        to: 7
        weight: 0.797686453839822
      - from: 7
        to: 5
        weight: -0.24626668842166022
      - from: 6
        to: 7
        weight: -0.8380575375369023
      - from: 7
        to: 6
        weight: -0.23748103806141008
      - from: 6
        to: 8
        weight: -0.8429631069074739
      - from: 8
        to: 6
        weight: 0.9943242337185931
      - from: 7
        to: 8
        weight: -0.21985205024046908
      - from: 8
        to: 7
        weight: 0.9933201547448862
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 5975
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.07628725578871935
        w_xy: 0.5876915229596191
        w_out: 1.8771755063825397
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2045477808970495
        w_xy: 0.3389866249411976
        w_out: 1.9951133359917383
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4691825054455881
        w_xy: 0.06343377428154477
        w_out: 1.955036941978134
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6966576822140843
        w_xy: -0.21714307096214627
        w_out: 1.760120399804719
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8689571349773075
        w_xy: -0.4805220492204517
        w_out: 1.4258012214800349
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9724346393489715
        w_xy: -0.7058433807418789
        w_out: 0.9785576949550406
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9988947122852088
        w_xy: -0.8752614751914223
        w_out: 0.4538117871622781
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.946241699465738
        w_xy: -0.975358313562762
        w_out: -0.1068762979121972
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8186457524263038
        w_xy: -0.9982061636729631
        w_out: -0.6590997133693545
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9044297312223462
      - from: 1
        to: 0
        weight: -0.9519928503156251
      - from: 0
        to: 2
        weight: -0.8179691873422521
      - from: 2
        to: 0
        weight: 0.5191605483605816
      - from: 1
        to: 2
        weight: 0.7497458822199246
      - from: 2
        to: 1
        weight: -0.9995866950420957
      - from: 1
        to: 3
        weight: -0.945860303849984
      - from: 3
        to: 1
        weight: 0.26046647913394627
      - from: 2
        to: 3
        weight: 0.5356816905792321
      - from: 3
        to: 2
        weight: -0.9680126485458623
      - from: 2
        to: 4
        weight: -0.9988386929089814
      - from: 4
        to: 2
        weight: -0.018856698092539575
      - from: 3
        to: 4
        weight: 0.27919117411837374
      - from: 4
        to: 3
        weight: -0.8597713950505866
      - from: 3
        to: 5
        weight: -0.9727084329818938
      - from: 5
        to: 3
        weight: -0.2966864130402508
      - from: 4
        to: 5
        weight: 0.0005885421075863052
      - from: 5
        to: 4
        weight: -0.6834357095091829
      - from: 4
        to: 6
        weight: -0.8695390569924678
      - from: 6
        to: 4
        weight: -0.5510183785768075
      - from: 5
        to: 6
        weight: -0.27806070280609707
      - from: 6
        to: 5
        weight: -0.45297148846755664
      - from: 5
        to: 7
        weight: -0.6975016440240431
      - from: 7
        to: 5
        weight: -0.7617093440147743
      - from: 6
        to: 7
        weight: -0.5346873662045961
      - from: 7
        to: 6
        weight: -0.18663164232622675
      - from: 6
        to: 8
        weight: -0.47022166474732163
      - from: 8
        to: 6
        weight: -0.9120724531603558
      - from: 7
        to: 8
        weight: -0.748966455895084
      - from: 8
        to: 7
        weight: 0.0944895465757508
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 6026
  body:
    core:
      back:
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
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.7715827975017162
        w_xy: -0.9976786288131352
        w_out: 0.7396316835470068
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.721061435759625
        w_xy: -0.989629314535257
        w_out: 0.8785713171857009
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6663780438919787
        w_xy: -0.9758677726773686
        w_out: 1.0124397597881927
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6078482592537013
        w_xy: -0.9564734360713287
        w_out: 1.1404643109113004
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5458099209176175
        w_xy: -0.9315582505364759
        w_out: 1.2619060015682504
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.48062111963756454
        w_xy: -0.9012660287184978
        w_out: 1.3760638596227641
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4126581309170169
        w_xy: -0.8657716199901714
        w_out: 1.482278955861977
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.34231324311373373
        w_xy: -0.8252799012053815
        w_out: 1.5799382073939021
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2699924931168015
        w_xy: -0.7800245941318723
        w_out: 1.668477916415887
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.03923358352266861
      - from: 1
        to: 0
        weight: 0.9970662277902349
      - from: 0
        to: 2
        weight: -0.7193306408882613
      - from: 2
        to: 0
        weight: 0.6654438719416521
      - from: 1
        to: 2
        weight: -0.03674061676199202
      - from: 2
        to: 1
        weight: 0.9999998040028208
      - from: 1
        to: 3
        weight: -0.7699934039550183
      - from: 3
        to: 1
        weight: 0.7201932650189072
      - from: 2
        to: 3
        weight: -0.11250274697021904
      - from: 3
        to: 2
        weight: 0.9971612932566527
      - from: 2
        to: 4
        weight: -0.8162116972653757
      - from: 4
        to: 2
        weight: 0.7707856391286001
      - from: 3
        to: 4
        weight: -0.18761550141255898
      - from: 4
        to: 3
        weight: 0.9885670796858017
      - from: 3
        to: 5
        weight: -0.8577187447589733
      - from: 5
        to: 3
        weight: 0.8169289706306846
      - from: 4
        to: 5
        weight: -0.26164532265368395
      - from: 5
        to: 4
        weight: 0.9742667698480637
      - from: 4
        to: 6
        weight: -0.8942749641013207
      - from: 6
        to: 4
        weight: 0.8583569161509603
      - from: 5
        to: 6
        weight: -0.3341649040440978
      - from: 6
        to: 5
        weight: 0.9543429063915378
      - from: 5
        to: 7
        weight: -0.9256693495741344
      - from: 7
        to: 5
        weight: 0.894830349938494
      - from: 6
        to: 7
        weight: -0.40475565617176024
      - from: 7
        to: 6
        weight: 0.9289104916111891
      - from: 6
        to: 8
        weight: -0.9517206900189299
      - from: 8
        to: 6
        weight: 0.9261387441205177
      - from: 7
        to: 8
        weight: -0.47301012299704637
      - from: 8
        to: 7
        weight: 0.8981163236454726
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 6354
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.423059500587854
        w_xy: 0.7013151072584385
        w_out: 1.6426916888902379
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.998513816586025
        w_xy: 0.9230167150866324
        w_out: -0.4456997745787573
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3219295948750676
        w_xy: -0.012654243234925689
        w_out: -1.9752273698152405
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.758322811008629
        w_xy: -0.9324580198184861
        w_out: -1.0280132848994583
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8877126773503689
        w_xy: -0.6830507587417529
        w_out: 1.2082287819943642
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.09600221659625977
        w_xy: 0.42283526001520366
        w_out: 1.9294702827483219
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9593397327966473
        w_xy: 0.9985272725926909
        w_out: 0.2313450093648063
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6197591758914333
        w_xy: 0.3221638749464886
        w_out: -1.7568642492576496
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4969386921872845
        w_xy: -0.7581614711380665
        w_out: -1.5421377957687186
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.423059500587854
      - from: 1
        to: 0
        weight: -0.998513816586025
      - from: 0
        to: 2
        weight: -0.423059500587854
      - from: 2
        to: 0
        weight: -0.3219295948750676
      - from: 1
        to: 2
        weight: -0.998513816586025
      - from: 2
        to: 1
        weight: -0.3219295948750676
      - from: 1
        to: 3
        weight: -0.998513816586025
      - from: 3
        to: 1
        weight: 0.758322811008629
      - from: 2
        to: 3
        weight: -0.3219295948750676
      - from: 3
        to: 2
        weight: 0.758322811008629
      - from: 2
        to: 4
        weight: -0.3219295948750676
      - from: 4
        to: 2
        weight: 0.8877126773503689
      - from: 3
        to: 4
        weight: 0.758322811008629
      - from: 4
        to: 3
        weight: 0.8877126773503689
      - from: 3
        to: 5
        weight: 0.758322811008629
      - from: 5
        to: 3
        weight: -0.09600221659625977
      - from: 4
        to: 5
        weight: 0.8877126773503689
      - from: 5
        to: 4
        weight: -0.09600221659625977
      - from: 4
        to: 6
        weight: 0.8877126773503689
      - from: 6
        to: 4
        weight: -0.9593397327966473
      - from: 5
        to: 6
        weight: -0.09600221659625977
      - from: 6
        to: 5
        weight: -0.9593397327966473
      - from: 5
        to: 7
        weight: -0.09600221659625977
      - from: 7
        to: 5
        weight: -0.6197591758914333
      - from: 6
        to: 7
        weight: -0.9593397327966473
      - from: 7
        to: 6
        weight: -0.6197591758914333
      - from: 6
        to: 8
        weight: -0.9593397327966473
      - from: 8
        to: 6
        weight: 0.4969386921872845
      - from: 7
        to: 8
        weight: -0.6197591758914333
      - from: 8
        to: 7
        weight: 0.4969386921872845
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 6418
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8900209633507672
        w_xy: 0.5805534114022195
        w_out: -1.3072988493766438
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9540998913239451
        w_xy: -0.7094072424574022
        w_out: 1.0336670720403651
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9909137161636742
        w_xy: 0.8179884984865283
        w_out: -0.7304964177153032
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.999410417279533
        w_xy: -0.9031942767737358
        w_out: 0.4064505276327098
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9793471863090795
        w_xy: 0.9625896704987935
        w_out: -0.0707895900531755
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9312973657991216
        w_xy: -0.9944773505347498
        w_out: -0.26689428610031607
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8566340649216224
        w_xy: 0.9979460696497662
        w_out: 0.5969511828332892
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7574909204343481
        w_xy: -0.9728967030192057
        w_out: -0.9099491366677374
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6367011242116568
        w_xy: 0.9200450808939916
        w_out: 1.1969436737917853
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.6170799676941777
      - from: 1
        to: 0
        weight: 0.9917925922355502
      - from: 0
        to: 2
        weight: -0.23056842402871322
      - from: 2
        to: 0
        weight: -0.7452934983285466
      - from: 1
        to: 2
        weight: 0.7408097748654311
      - from: 2
        to: 1
        weight: -0.9560849887528344
      - from: 1
        to: 3
        weight: 0.3911772449330556
      - from: 3
        to: 1
        weight: 0.6223381875064345
      - from: 2
        to: 3
        weight: -0.8433696237360456
      - from: 3
        to: 2
        weight: 0.8930555544432468
      - from: 2
        to: 4
        weight: -0.5406074795871046
      - from: 4
        to: 2
        weight: -0.4815984549266552
      - from: 3
        to: 4
        weight: 0.9218286840206011
      - from: 4
        to: 3
        weight: -0.8045054676137168
      - from: 3
        to: 5
        weight: 0.6745888929807327
      - from: 5
        to: 3
        weight: 0.32709618902947335
      - from: 4
        to: 5
        weight: -0.9739448483780684
      - from: 5
        to: 4
        weight: 0.6929652046554879
      - from: 4
        to: 6
        weight: -0.7892927276773553
      - from: 6
        to: 4
        weight: -0.16324656714834174
      - from: 5
        to: 6
        weight: 0.9982288046210667
      - from: 6
        to: 5
        weight: -0.5616222271758187
      - from: 5
        to: 7
        weight: 0.8814411173746649
      - from: 7
        to: 5
        weight: -0.005268116043405253
      - from: 6
        to: 7
        weight: -0.9939865954632863
      - from: 7
        to: 6
        weight: 0.4142298946074128
      - from: 6
        to: 8
        weight: -0.9484007577703369
      - from: 8
        to: 6
        weight: 0.17363225343953353
      - from: 7
        to: 8
        weight: 0.9613394495845042
      - from: 8
        to: 7
        weight: -0.2550002052798913
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 6545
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.49038793516179824
        w_xy: 0.842282203105426
        w_out: -1.4537729199880691
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9721900213876158
        w_xy: -0.7482625104697342
        w_out: -0.9251067183194319
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.0397466733296003
        w_xy: -0.43425512577492814
        w_out: 1.9582330328670685
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9505161853670113
        w_xy: 0.985061558005203
        w_out: -0.14271652546595395
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5580625526420159
        w_xy: -0.1028983235555359
        w_out: -1.880409801103018
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.646205025665623
        w_xy: -0.9289511667519846
        w_out: 1.1681028098142434
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9104377475627115
        w_xy: 0.6094548117519298
        w_out: 1.2434440720424476
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.14974389333364177
        w_xy: 0.5966158404130508
        w_out: -1.8461520818817556
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9920929986144572
        w_xy: -0.934789055077839
        w_out: -0.2367385004844907
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.49038793516179824
      - from: 1
        to: 0
        weight: 0.9721900213876158
      - from: 0
        to: 2
        weight: -0.49038793516179824
      - from: 2
        to: 0
        weight: -0.0397466733296003
      - from: 1
        to: 2
        weight: 0.9721900213876158
      - from: 2
        to: 1
        weight: -0.0397466733296003
      - from: 1
        to: 3
        weight: 0.9721900213876158
      - from: 3
        to: 1
        weight: -0.9505161853670113
      - from: 2
        to: 3
        weight: -0.0397466733296003
      - from: 3
        to: 2
        weight: -0.9505161853670113
      - from: 2
        to: 4
        weight: -0.0397466733296003
      - from: 4
        to: 2
        weight: 0.5580625526420159
      - from: 3
        to: 4
        weight: -0.9505161853670113
      - from: 4
        to: 3
        weight: 0.5580625526420159
      - from: 3
        to: 5
        weight: -0.9505161853670113
      - from: 5
        to: 3
        weight: 0.646205025665623
      - from: 4
        to: 5
        weight: 0.5580625526420159
      - from: 5
        to: 4
        weight: 0.646205025665623
      - from: 4
        to: 6
        weight: 0.5580625526420159
      - from: 6
        to: 4
        weight: -0.9104377475627115
      - from: 5
        to: 6
        weight: 0.646205025665623
      - from: 6
        to: 5
        weight: -0.9104377475627115
      - from: 5
        to: 7
        weight: 0.646205025665623
      - from: 7
        to: 5
        weight: -0.14974389333364177
      - from: 6
        to: 7
        weight: -0.9104377475627115
      - from: 7
        to: 6
        weight: -0.14974389333364177
      - from: 6
        to: 8
        weight: -0.9104377475627115
      - from: 8
        to: 6
        weight: 0.9920929986144572
      - from: 7
        to: 8
        weight: -0.14974389333364177
      - from: 8
        to: 7
        weight: 0.9920929986144572
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 6753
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
                    attachment:
                      type: hinge
                      rotation: 1
      left:
        type: hinge
        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.21246963808540642
        w_xy: -0.511730253160278
        w_out: 1.8605390198140743
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3072697859968663
        w_xy: -0.5935144525136477
        w_out: 1.779617311602785
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3991079679425826
        w_xy: -0.6695773942340257
        w_out: 1.6815407572294703
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4870988981519549
        w_xy: -0.7391858599742236
        w_out: 1.5672547780447788
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5703943769240954
        w_xy: -0.8016688501246266
        w_out: 1.4378610482000052
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6481914669561257
        w_xy: -0.8564240519988002
        w_out: 1.2946068749197728
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7197402333588725
        w_xy: -0.9029236459028166
        w_out: 1.1388731749262682
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7843509727490768
        w_xy: -0.9407193931199483
        w_out: 0.9721611629178449
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9663303637899596
        w_xy: -0.9980247026974388
        w_out: 0.19704749397050886
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9191365581369105
      - from: 1
        to: 0
        weight: -0.9926266164648203
      - from: 0
        to: 2
        weight: -0.5611089925748873
      - from: 2
        to: 0
        weight: -0.028916372959198564
      - from: 0
        to: 8
        weight: 0.5382155773972306
      - from: 8
        to: 0
        weight: -0.8667297996416471
      - from: 1
        to: 2
        weight: 0.8760755567820094
      - from: 2
        to: 1
        weight: -0.9759558812931064
      - from: 1
        to: 3
        weight: -0.6395755939821431
      - from: 3
        to: 1
        weight: -0.12679921865657945
      - from: 2
        to: 3
        weight: 0.8245695142910618
      - from: 3
        to: 2
        weight: -0.9498772959643106
      - from: 2
        to: 4
        weight: -0.7118769255573876
      - from: 4
        to: 2
        weight: -0.22345976724809746
      - from: 3
        to: 4
        weight: 0.7651149296751663
      - from: 4
        to: 3
        weight: -0.9146422483001415
      - from: 3
        to: 5
        weight: -0.7773160294701946
      - from: 5
        to: 3
        weight: -0.3179662471499288
      - from: 4
        to: 5
        weight: 0.6982849229225732
      - from: 5
        to: 4
        weight: -0.8705903909991038
      - from: 4
        to: 6
        weight: -0.8352620972016285
      - from: 6
        to: 4
        weight: -0.40940765119583955
      - from: 5
        to: 6
        weight: 0.6247237103360649
      - from: 6
        to: 5
        weight: -0.8181463675113505
      - from: 5
        to: 7
        weight: -0.8851565503027462
      - from: 7
        to: 5
        weight: -0.4969025184059774
      - from: 6
        to: 7
        weight: 0.5451403945284239
      - from: 7
        to: 6
        weight: -0.7578157186344355
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 6963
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.13342764188222492
        w_xy: -0.9999339117419734
        w_out: 1.3251226316448086
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5941963609331465
        w_xy: -0.8818888971760075
        w_out: 0.4399597602362579
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9080921605565305
        w_xy: -0.5458593821066025
        w_out: -0.5539519670472457
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9975265607180538
        w_xy: -0.07490483834633933
        w_out: -1.4109383478087905
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8403932472216069
        w_xy: 0.41456461565318803
        w_out: -1.919170263043981
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.47553229047135975
        w_xy: 0.8015623626622559
        w_out: -1.9530234073134232
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.00687030802490668
        w_xy: 0.9904306493653783
        w_out: -1.504129991014962
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.4875747099933454
        w_xy: 0.9344851833650029
        w_out: -0.6834470830542664
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8477608358429323
        w_xy: 0.6475545143804602
        w_out: 0.30616965715806954
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9356518128695048
      - from: 1
        to: 0
        weight: 0.425947229828638
      - from: 0
        to: 2
        weight: 0.7547129623405404
      - from: 2
        to: 0
        weight: -0.8488700094959849
      - from: 1
        to: 2
        weight: -0.9899710555375454
      - from: 2
        to: 1
        weight: -0.06239024850161335
      - from: 1
        to: 3
        weight: 0.34550522392424415
      - from: 3
        to: 1
        weight: -0.4894025649458769
      - from: 2
        to: 3
        weight: -0.799590147489045
      - from: 3
        to: 2
        weight: -0.5353061615990329
      - from: 2
        to: 4
        weight: -0.14910418345469487
      - from: 4
        to: 2
        weight: -0.008965036741867953
      - from: 3
        to: 4
        weight: -0.41156726949851546
      - from: 4
        to: 3
        weight: -0.8759055815120628
      - from: 3
        to: 5
        weight: -0.6068581535360066
      - from: 5
        to: 3
        weight: 0.47368846114089413
      - from: 4
        to: 5
        weight: 0.07818643416913233
      - from: 5
        to: 4
        weight: -0.9999994514794133
      - from: 4
        to: 6
        weight: -0.91460947373864
      - from: 6
        to: 4
        weight: 0.8392560733449841
      - from: 5
        to: 6
        weight: 0.5486140857081265
      - from: 6
        to: 5
        weight: -0.8769143608855373
      - from: 5
        to: 7
        weight: -0.9962884508977722
      - from: 7
        to: 5
        weight: 0.9973771279062575
      - from: 6
        to: 7
        weight: 0.8834358034098924
      - from: 7
        to: 6
        weight: -0.5370743711722379
      - from: 6
        to: 8
        weight: -0.8317057492652385
      - from: 8
        to: 6
        weight: 0.9089674054769142
      - from: 7
        to: 8
        weight: 0.9998906577235094
      - from: 8
        to: 7
        weight: -0.06448082383045137
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 7382
  body:
    core:
      back:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.4102618078715472
        w_xy: 0.4198942557157895
        w_out: 1.9999719753242993
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.34767450643365216
        w_xy: 0.48028550530484787
        w_out: 1.9946813530585856
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.28349660638890056
        w_xy: 0.5384794656434875
        w_out: 1.9802651339412551
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.21802171936688544
        w_xy: 0.5942099014152571
        w_out: 1.956789271666409
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.1515493906668858
        w_xy: 0.6472218478417285
        w_out: 1.9243611674761232
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.08438372884868584
        w_xy: 0.697272777137365
        w_out: 1.8831291788035538
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.016832014446632057
        w_xy: 0.744133708065592
        w_out: 1.8332819405429084
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.05079670582796356
        w_xy: 0.7875902535198699
        w_out: 1.7750475020514658
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.11819303296464502
        w_xy: 0.8274436013371598
        w_out: 1.708692283831796
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9978688816406498
      - from: 1
        to: 0
        weight: -0.6651301191904927
      - from: 0
        to: 2
        weight: 0.5255282855010939
      - from: 2
        to: 0
        weight: -0.9531595298871355
      - from: 1
        to: 2
        weight: 0.9911753189404922
      - from: 2
        to: 1
        weight: -0.7140872694420515
      - from: 1
        to: 3
        weight: 0.5818384399315809
      - from: 3
        to: 1
        weight: -0.9305324175627545
      - from: 2
        to: 3
        weight: 0.9799471641080852
      - from: 3
        to: 2
        weight: -0.7597774956168362
      - from: 2
        to: 4
        weight: 0.6354867040168012
      - from: 4
        to: 2
        weight: -0.9036481522414713
      - from: 3
        to: 4
        weight: 0.964235785555848
      - from: 4
        to: 3
        weight: -0.8019917665412754
      - from: 3
        to: 5
        weight: 0.6862276388403693
      - from: 5
        to: 3
        weight: -0.872629728489109
      - from: 4
        to: 5
        weight: 0.9441130622866248
      - from: 5
        to: 4
        weight: -0.8405369534144947
      - from: 4
        to: 6
        weight: 0.7338291064147499
      - from: 6
        to: 4
        weight: -0.8376190545005281
      - from: 5
        to: 6
        weight: 0.9196710550497835
      - from: 6
        to: 5
        weight: -0.8752367133657728
      - from: 5
        to: 7
        weight: 0.7780733317043623
      - from: 7
        to: 5
        weight: -0.7987763028746435
      - from: 6
        to: 7
        weight: 0.8910215851665315
      - from: 7
        to: 6
        weight: -0.9059322962169524
      - from: 6
        to: 8
        weight: 0.8187578989386975
      - from: 8
        to: 6
        weight: -0.7562791778304266
      - from: 7
        to: 8
        weight: 0.8582957229513168
      - from: 8
        to: 7
        weight: -0.93248327075891
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 7597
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8973363751331661
        w_xy: -0.14222711449276454
        w_out: 1.768890125810152
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8085102799497227
        w_xy: 0.8096576744010175
        w_out: -0.0019523720634276344
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.14415936685239264
        w_xy: 0.8964729912116707
        w_out: -1.7707088803594138
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9428035886857449
        w_xy: 0.025462004680006853
        w_out: -1.647571759068503
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7341201107652117
        w_xy: -0.8727535692262001
        w_out: 0.23589454441767232
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.25892559423491984
        w_xy: -0.83848558463626
        w_out: 1.8673220227822882
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9753252126289818
        w_xy: 0.0916527226640952
        w_out: 1.5036306657051026
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6496497745215363
        w_xy: 0.9238657278067622
        w_out: -0.4665976604087883
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3701365270443823
        w_xy: 0.7689849738237045
        w_out: -1.9382950585429437
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.8443602070021015
      - from: 1
        to: 0
        weight: -0.7401472815329464
      - from: 0
        to: 2
        weight: -0.7814854003034927
      - from: 2
        to: 0
        weight: 0.35350665952993937
      - from: 1
        to: 2
        weight: -0.8673949171493344
      - from: 2
        to: 1
        weight: 0.2503001778999466
      - from: 1
        to: 3
        weight: -0.9161108743128851
      - from: 3
        to: 1
        weight: 0.992420533974895
      - from: 2
        to: 3
        weight: 0.036328540741642365
      - from: 3
        to: 2
        weight: 0.973317278053646
      - from: 2
        to: 4
        weight: -0.07192817362332181
      - from: 4
        to: 2
        weight: 0.5709940515582367
      - from: 3
        to: 4
        weight: 0.9012371852188237
      - from: 4
        to: 3
        weight: 0.6564046764131202
      - from: 3
        to: 5
        weight: 0.8491053606364455
      - from: 5
        to: 3
        weight: -0.460504487681095
      - from: 4
        to: 5
        weight: 0.8032292778141198
      - from: 5
        to: 4
        weight: -0.36183598627206726
      - from: 4
        to: 6
        weight: 0.8629219941089354
      - from: 6
        to: 4
        weight: -0.9999822795781518
      - from: 5
        to: 6
        weight: -0.1529797549420117
      - from: 6
        to: 5
        weight: -0.993477132245921
      - from: 5
        to: 7
        weight: -0.045240497046754355
      - from: 7
        to: 5
        weight: -0.471040454101581
      - from: 6
        to: 7
        weight: -0.9457393200635714
      - from: 7
        to: 6
        weight: -0.563649011032947
      - from: 6
        to: 8
        weight: -0.9050662971114013
      - from: 8
        to: 6
        weight: 0.5611791514082698
      - from: 7
        to: 8
        weight: -0.7280345368531004
      - from: 8
        to: 7
        weight: 0.4684034425500885
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 7720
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.9051148793005496
        w_xy: 0.9516567571058582
        w_out: -0.733808042407794
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5438364297888802
        w_xy: -0.4332236816554535
        w_out: -1.7439890266713431
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7578027011508374
        w_xy: -0.8343069057995058
        w_out: 1.2062126260578578
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7491069126022553
        w_xy: 0.6592173091628727
        w_out: 1.4172551053611282
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5548876978192554
        w_xy: 0.6557408290023419
        w_out: -1.5901128672491291
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8994126128400407
        w_xy: -0.8368416912947093
        w_out: -0.9865318636884626
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3112585038275515
        w_xy: -0.429060589212284
        w_out: 1.8573405660453628
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9837250377804914
        w_xy: 0.9530638612210554
        w_out: 0.48342308067409
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.0447911065034864
        w_xy: 0.1708985654457753
        w_out: -1.9882882243506204
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9051148793005496
      - from: 1
        to: 0
        weight: 0.5438364297888802
      - from: 0
        to: 2
        weight: -0.9051148793005496
      - from: 2
        to: 0
        weight: 0.7578027011508374
      - from: 1
        to: 2
        weight: 0.5438364297888802
      - from: 2
        to: 1
        weight: 0.7578027011508374
      - from: 1
        to: 3
        weight: 0.5438364297888802
      - from: 3
        to: 1
        weight: -0.7491069126022553
      - from: 2
        to: 3
        weight: 0.7578027011508374
      - from: 3
        to: 2
        weight: -0.7491069126022553
      - from: 2
        to: 4
        weight: 0.7578027011508374
      - from: 4
        to: 2
        weight: -0.5548876978192554
      - from: 3
        to: 4
        weight: -0.7491069126022553
      - from: 4
        to: 3
        weight: -0.5548876978192554
      - from: 3
        to: 5
        weight: -0.7491069126022553
      - from: 5
        to: 3
        weight: 0.8994126128400407
      - from: 4
        to: 5
        weight: -0.5548876978192554
      - from: 5
        to: 4
        weight: 0.8994126128400407
      - from: 4
        to: 6
        weight: -0.5548876978192554
      - from: 6
        to: 4
        weight: 0.3112585038275515
      - from: 5
        to: 6
        weight: 0.8994126128400407
      - from: 6
        to: 5
        weight: 0.3112585038275515
      - from: 5
        to: 7
        weight: 0.8994126128400407
      - from: 7
        to: 5
        weight: -0.9837250377804914
      - from: 6
        to: 7
        weight: 0.3112585038275515
      - from: 7
        to: 6
        weight: -0.9837250377804914
      - from: 6
        to: 8
        weight: 0.3112585038275515
      - from: 8
        to: 6
        weight: -0.0447911065034864
      - from: 7
        to: 8
        weight: -0.9837250377804914
      - from: 8
        to: 7
        weight: -0.0447911065034864
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 8428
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.7135927804152278
        w_xy: -0.841693253587013
        w_out: 1.2471132534691591
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9931458963407556
        w_xy: 0.9960732378083358
        w_out: -0.02849892940483833
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8567380517818369
        w_xy: -0.7332661982115092
        w_out: -1.202051649032272
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3615011729231354
        w_xy: 0.16334404771038616
        w_out: 1.9291449204154536
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.2851438481424704
        w_xy: 0.4749917640920339
        w_out: -1.8482511911310346
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8123615933298897
        w_xy: -0.9143859791543371
        w_out: 0.9932513174100003
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9993365706951723
        w_xy: 0.970806381865461
        w_out: 0.2777536704786179
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7677577370592841
        w_xy: -0.6206223203855197
        w_out: -1.4324266229874887
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.21461764348846032
        w_xy: 0.010501972165819409
        w_out: 1.9871539319441704
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.7135927804152278
      - from: 1
        to: 0
        weight: -0.9931458963407556
      - from: 0
        to: 2
        weight: 0.7135927804152278
      - from: 2
        to: 0
        weight: 0.8567380517818369
      - from: 1
        to: 2
        weight: -0.9931458963407556
      - from: 2
        to: 1
        weight: 0.8567380517818369
      - from: 1
        to: 3
        weight: -0.9931458963407556
      - from: 3
        to: 1
        weight: -0.3615011729231354
      - from: 2
        to: 3
        weight: 0.8567380517818369
      - from: 3
        to: 2
        weight: -0.3615011729231354
      - from: 2
        to: 4
        weight: 0.8567380517818369
      - from: 4
        to: 2
        weight: -0.2851438481424704
      - from: 3
        to: 4
        weight: -0.3615011729231354
      - from: 4
        to: 3
        weight: -0.2851438481424704
      - from: 3
        to: 5
        weight: -0.3615011729231354
      - from: 5
        to: 3
        weight: 0.8123615933298897
      - from: 4
        to: 5
        weight: -0.2851438481424704
      - from: 5
        to: 4
        weight: 0.8123615933298897
      - from: 4
        to: 6
        weight: -0.2851438481424704
      - from: 6
        to: 4
        weight: -0.9993365706951723
      - from: 5
        to: 6
        weight: 0.8123615933298897
      - from: 6
        to: 5
        weight: -0.9993365706951723
      - from: 5
        to: 7
        weight: 0.8123615933298897
      - from: 7
        to: 5
        weight: 0.7677577370592841
      - from: 6
        to: 7
        weight: -0.9993365706951723
      - from: 7
        to: 6
        weight: 0.7677577370592841
      - from: 6
        to: 8
        weight: -0.9993365706951723
      - from: 8
        to: 6
        weight: -0.21461764348846032
      - from: 7
        to: 8
        weight: 0.7677577370592841
      - from: 8
        to: 7
        weight: -0.21461764348846032
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 8557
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
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.3978993562761885
        w_xy: 0.18947815435299137
        w_out: 1.9107153376457473
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5865286507411621
        w_xy: 0.39693107148774504
        w_out: 1.73814851520482
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.747510516541629
        w_xy: 0.5856736946414353
        w_out: 1.4836499115598225
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8732566889860465
        w_xy: 0.7468091895281335
        w_out: 1.1592159261715491
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.957839821936934
        w_xy: 0.872742049782429
        w_out: 0.7801395297346609
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9972728874263914
        w_xy: 0.9575361292910873
        w_out: 0.3642893934822583
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9896971137409395
        w_xy: 0.997194456616438
        w_out: -0.06873239330556616
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.935469603065242
        w_xy: 0.9898476417904101
        w_out: -0.4985143145924313
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8371464986178195
        w_xy: 0.935841994475043
        w_out: -0.90479757313961
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7416913016028535
      - from: 1
        to: 0
        weight: 0.955104439923607
      - from: 0
        to: 2
        weight: 0.8729365553152804
      - from: 2
        to: 0
        weight: 0.1911586789076629
      - from: 1
        to: 2
        weight: -0.5794455548832503
      - from: 2
        to: 1
        weight: 0.8686505381864191
      - from: 1
        to: 3
        weight: 0.9576509664438492
      - from: 3
        to: 1
        weight: 0.398501673633236
      - from: 2
        to: 3
        weight: -0.38988625813781846
      - from: 3
        to: 2
        weight: 0.7412507188737698
      - from: 2
        to: 4
        weight: 0.997224212265668
      - from: 4
        to: 2
        weight: 0.5870603402948026
      - from: 3
        to: 4
        weight: -0.18194874151256474
      - from: 4
        to: 3
        weight: 0.5789102767174105
      - from: 3
        to: 5
        weight: 0.9897909133325216
      - from: 5
        to: 3
        weight: 0.7479465158350017
      - from: 4
        to: 5
        weight: 0.03456536356273363
      - from: 5
        to: 4
        weight: 0.38928151614989037
      - from: 4
        to: 6
        weight: 0.9357014559413729
      - from: 6
        to: 4
        weight: 0.8735764461512325
      - from: 5
        to: 6
        weight: 0.24945014767961274
      - from: 6
        to: 5
        weight: 0.18130304166035335
      - from: 5
        to: 7
        weight: 0.8375054758394865
      - from: 7
        to: 5
        weight: 0.9580282644563277
      - from: 6
        to: 7
        weight: 0.4525765033640422
      - from: 7
        to: 6
        weight: -0.03522158467466882
      - from: 6
        to: 8
        weight: 0.6998316750545911
      - from: 8
        to: 6
        weight: 0.9973211326118144
      - from: 7
        to: 8
        weight: 0.6343695847469024
      - from: 8
        to: 7
        weight: -0.2500859575020162
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 8713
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.5233235056945963
        w_xy: 0.153211776963109
        w_out: 1.8771755063825397
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.2651730294560251
        w_xy: -0.12819181218423703
        w_out: 1.9951133359917383
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.013979316510597764
        w_xy: -0.39944252965673865
        w_out: 1.955036941978134
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.29202449186924206
        w_xy: -0.6390571490354641
        w_out: 1.760120399804719
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5469411448882646
        w_xy: -0.828058042650462
        w_out: 1.4258012214800349
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7585397172660554
        w_xy: -0.9514762215576812
        w_out: 0.9785576949550406
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9100614697717182
        w_xy: -0.9995368888224548
        w_out: 0.4538117871622781
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9895057848702855
        w_xy: -0.9684336095482601
        w_out: -0.1068762979121972
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9905806231346813
        w_xy: -0.8606297829004341
        w_out: -0.6590997133693545
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9994345695902294
      - from: 1
        to: 0
        weight: -0.7070347484111807
      - from: 0
        to: 2
        weight: -0.46486913381093825
      - from: 2
        to: 0
        weight: 0.8522406891458834
      - from: 1
        to: 2
        weight: 0.9692250346760097
      - from: 2
        to: 1
        weight: -0.8760743441247647
      - from: 1
        to: 3
        weight: -0.693149880751115
      - from: 3
        to: 1
        weight: 0.6727285370332463
      - from: 2
        to: 3
        weight: 0.8622522710232161
      - from: 3
        to: 2
        weight: -0.9757283040323924
      - from: 2
        to: 4
        weight: -0.866532723755081
      - from: 4
        to: 2
        weight: 0.43993586417496816
      - from: 3
        to: 4
        weight: 0.6869885883961344
      - from: 4
        to: 3
        weight: -0.9981039722023561
      - from: 3
        to: 5
        weight: -0.9712856332521126
      - from: 5
        to: 3
        weight: 0.172299995811268
      - from: 4
        to: 5
        weight: 0.45731498003960497
      - from: 5
        to: 4
        weight: -0.941429181725571
      - from: 4
        to: 6
        weight: -0.9991121133149865
      - from: 6
        to: 4
        weight: -0.10898213994846362
      - from: 5
        to: 6
        weight: 0.19142173933516538
      - from: 6
        to: 5
        weight: -0.8101926114427918
      - from: 5
        to: 7
        weight: -0.9478082893246674
      - from: 7
        to: 5
        weight: -0.3816328220849588
      - from: 6
        to: 7
        weight: -0.0896322228079614
      - from: 7
        to: 6
        weight: -0.6147882797739544
      - from: 6
        to: 8
        weight: -0.8214374562180712
      - from: 8
        to: 6
        weight: -0.6240579461025919
      - from: 7
        to: 8
        weight: -0.36358725686360127
      - from: 8
        to: 7
        weight: -0.3706923319606171
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 8855
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.9516057055218584
        w_xy: -0.9197811360655069
        w_out: 1.9979348004937163
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9204096283152245
        w_xy: 0.9511113676578375
        w_out: -1.998078026741687
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8818799097174754
        w_xy: -0.9748633324884629
        w_out: 1.9823009635133173
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8363235468855358
        w_xy: 0.9908477796118867
        w_out: -1.950729319319648
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7841035238841216
        w_xy: -0.9989373481233206
        w_out: 1.90361465076061
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7256359195007077
        w_xy: 0.9990675819451154
        w_out: -1.841332358171927
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6613865920122581
        w_xy: -0.991237443400006
        w_out: 1.764378694509689
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5918674673188539
        w_xy: 0.9755093214791172
        w_out: -1.6733668113051976
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5176324600196397
        w_xy: -0.9520085347388569
        w_out: 1.5690218731951717
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9680688129044679
      - from: 1
        to: 0
        weight: 0.8957596743852024
      - from: 0
        to: 2
        weight: -0.9811642166105744
      - from: 2
        to: 0
        weight: -0.8202541464383563
      - from: 1
        to: 2
        weight: 0.9418576746454491
      - from: 2
        to: 1
        weight: -0.8525499472430941
      - from: 1
        to: 3
        weight: 0.9600292002249129
      - from: 3
        to: 1
        weight: 0.765979105747429
      - from: 2
        to: 3
        weight: -0.90814200121554
      - from: 3
        to: 2
        weight: 0.8025472711913366
      - from: 2
        to: 4
        weight: -0.9312448615561557
      - from: 4
        to: 2
        weight: -0.7056008954439472
      - from: 3
        to: 4
        weight: 0.8671904324144408
      - from: 4
        to: 3
        weight: -0.7461500576366318
      - from: 3
        to: 5
        weight: 0.8950405485065658
      - from: 5
        to: 3
        weight: 0.6396005971339473
      - from: 4
        to: 5
        weight: -0.8193292622212155
      - from: 5
        to: 4
        weight: 0.6838076683924021
      - from: 4
        to: 6
        weight: -0.8517047298628099
      - from: 6
        to: 4
        weight: -0.5685040881057819
      - from: 5
        to: 6
        weight: 0.7649398389485723
      - from: 6
        to: 5
        weight: -0.61601683525296
      - from: 5
        to: 7
        weight: 0.8015826968338772
      - from: 7
        to: 5
        weight: 0.49287785124416245
      - from: 6
        to: 7
        weight: -0.7044555267351279
      - from: 7
        to: 6
        weight: 0.5433177021331074
      - from: 6
        to: 8
        weight: -0.7450738118391881
      - from: 8
        to: 6
        weight: -0.4133244614069099
      - from: 7
        to: 8
        weight: 0.63835825258589
      - from: 8
        to: 7
        weight: -0.4662895213085041
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 9115
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.700328326921145
        w_xy: 0.5211570844114904
        w_out: 1.9870577150603892
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.27712501718669985
        w_xy: 0.8640513586223404
        w_out: 1.8564145758581623
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.21262057156328865
        w_xy: 0.9994726765014565
        w_out: 1.2800157343042675
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6513124606471913
        w_xy: 0.8949041501458829
        w_out: 0.3962640416760232
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9336135051849759
        w_xy: 0.5754544042753749
        w_out: -0.5826371711677445
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9917385767796729
        w_xy: 0.11782858206666193
        w_out: -1.4216376070904913
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8117308888115925
        w_xy: -0.36808982254215533
        w_out: -1.9192794487212097
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.43681325068030996
        w_xy: -0.7656238007897815
        w_out: -1.9560706970633255
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.042990440321737336
        w_xy: -0.9793188997825195
        w_out: -1.5231771676849712
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.939519522638616
      - from: 1
        to: 0
        weight: 0.7602578479951254
      - from: 0
        to: 2
        weight: 0.07663891918225534
      - from: 2
        to: 0
        weight: -0.5958433978579882
      - from: 1
        to: 2
        weight: -0.9894356950133496
      - from: 2
        to: 1
        weight: 0.9776057953929674
      - from: 1
        to: 3
        weight: 0.54112208532362
      - from: 3
        to: 1
        weight: -0.14276918981479964
      - from: 2
        to: 3
        weight: -0.8017720676504064
      - from: 3
        to: 2
        weight: 0.9602144967110329
      - from: 2
        to: 4
        weight: 0.8756729301299583
      - from: 4
        to: 2
        weight: 0.3445862511532355
      - from: 3
        to: 4
        weight: -0.42158976704000456
      - from: 4
        to: 3
        weight: 0.712259889080816
      - from: 3
        to: 5
        weight: 0.9999602879563027
      - from: 5
        to: 3
        weight: 0.7492008601966289
      - from: 4
        to: 5
        weight: 0.05982317739052525
      - from: 5
        to: 4
        weight: 0.293279955942487
      - from: 4
        to: 6
        weight: 0.8841407180099612
      - from: 6
        to: 4
        weight: 0.9739200083971516
      - from: 5
        to: 6
        weight: 0.5268715920433837
      - from: 6
        to: 5
        weight: -0.19612132297005896
      - from: 5
        to: 7
        weight: 0.5560244058060034
      - from: 7
        to: 5
        weight: 0.9647849286557663
      - from: 6
        to: 7
        weight: 0.867409463407776
      - from: 7
        to: 6
        weight: -0.6384306434356378
      - from: 6
        to: 8
        weight: 0.09439747977800308
      - from: 8
        to: 6
        weight: 0.7239891040118305
      - from: 7
        to: 8
        weight: 0.9996680421960045
      - from: 8
        to: 7
        weight: -0.9274422557446621
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 9117
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.790024174313017
        w_xy: -0.6715906077498656
        w_out: 1.4671954747136071
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7505351908914537
        w_xy: 0.6244105446810135
        w_out: -1.38019551113291
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7081642274786242
        w_xy: -0.5748328076350516
        w_out: 1.287895734971278
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6630739843319595
        w_xy: 0.5230477701586356
        w_out: -1.19065056812835
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6154376034708146
        w_xy: -0.46925428161107885
        w_out: 1.0888334223088474
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5654380038284617
        w_xy: 0.41365890360274016
        w_out: -0.9828352651590411
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5132671788616895
        w_xy: -0.3564751168190896
        w_out: 0.8730631189901024
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.45912545931514515
        w_xy: 0.2979225012762694
        w_out: -0.7599384978531931
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.40322074397134916
        w_xy: -0.2382258931558319
        w_out: 0.6438957889677163
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.509718335119196
      - from: 1
        to: 0
        weight: 0.9407592725508471
      - from: 0
        to: 2
        weight: -0.15819889940651163
      - from: 2
        to: 0
        weight: -0.999490616803684
      - from: 1
        to: 2
        weight: 0.4554525891930373
      - from: 2
        to: 1
        weight: -0.9179517017777922
      - from: 1
        to: 3
        weight: 0.09673794861047798
      - from: 3
        to: 1
        weight: 0.9955949784216743
      - from: 2
        to: 3
        weight: -0.39943795092318235
      - from: 3
        to: 2
        weight: 0.8916192883730019
      - from: 2
        to: 4
        weight: -0.0349055337769484
      - from: 4
        to: 2
        weight: -0.9878763549990749
      - from: 3
        to: 4
        weight: 0.3418895109125393
      - from: 4
        to: 3
        weight: -0.8618631461676162
      - from: 3
        to: 5
        weight: -0.027060914811629228
      - from: 5
        to: 3
        weight: 0.9763643852770587
      - from: 4
        to: 5
        weight: -0.28302824940913734
      - from: 5
        to: 4
        weight: 0.8287975357685922
      - from: 4
        to: 6
        weight: 0.08892345219659968
      - from: 6
        to: 4
        weight: -0.961103274066808
      - from: 5
        to: 6
        weight: 0.2230801877641117
      - from: 6
        to: 5
        weight: -0.7925494258094143
      - from: 5
        to: 7
        weight: -0.15044453242793512
      - from: 7
        to: 5
        weight: 0.9421516225074681
      - from: 6
        to: 7
        weight: -0.16227552053231126
      - from: 7
        to: 6
        weight: 0.753258005403249
      - from: 6
        to: 8
        weight: 0.2113879207168918
      - from: 8
        to: 6
        weight: -0.919582203043623
      - from: 7
        to: 8
        weight: 0.10084773154829746
      - from: 8
        to: 7
        weight: -0.7110741496706864
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 9146
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: brick
                front:
                  type: brick
                  front:
                    type: brick
                left:
                  type: brick
                right:
                  type: brick
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.9301850405348873
        w_xy: -0.7799456397185257
        w_out: 1.9774916711268773
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.14025526137926791
        w_xy: 0.7903486606298303
        w_out: -0.7517286820923225
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9955437348700461
        w_xy: 0.4116446147136779
        w_out: -1.6271874852255384
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3236662915434588
        w_xy: -0.9821742954274594
        w_out: 1.5099950631677868
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9968047048823001
      - from: 1
        to: 0
        weight: 0.5618011581896185
      - from: 0
        to: 2
        weight: -0.8598580975064072
      - from: 2
        to: 0
        weight: 0.6842343018495723
      - from: 1
        to: 2
        weight: -0.30993339815954
      - from: 2
        to: 1
        weight: -0.935402401526617
      - from: 1
        to: 3
        weight: 0.6968278276080893
      - from: 3
        to: 1
        weight: 0.5497647617954997
      - from: 2
        to: 3
        weight: -0.8523763102868984
      - from: 3
        to: 2
        weight: -0.12590535620305238
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 9222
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9808613282750926
        w_xy: -0.9767260805616786
        w_out: 0.4092189819369679
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8112898701987074
        w_xy: 0.8229394909406329
        w_out: 1.1528320116103987
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.12562155106132597
        w_xy: -0.14564520854687885
        w_out: -1.9815162957015784
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6399601141757506
        w_xy: -0.6243003415635664
        w_out: 1.5496716641509005
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9984352466399613
        w_xy: 0.9971012230719601
        w_out: -0.1320133167854811
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7217621839993356
        w_xy: -0.7356025400344818
        w_out: -1.3696244575565801
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.014055274840090873
        w_xy: 0.006155006843961518
        w_out: 1.9999843947869893
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7409315605023571
        w_xy: 0.7272079945764228
        w_out: -1.358067053283804
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9964689737309845
        w_xy: -0.9979622822365474
        w_out: -0.14777595653626827
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9992024131091176
      - from: 1
        to: 0
        weight: -0.9254632637906964
      - from: 0
        to: 2
        weight: 0.9621956928968431
      - from: 2
        to: 0
        weight: 0.5627903089646383
      - from: 1
        to: 2
        weight: -0.6521775203124913
      - from: 2
        to: 1
        weight: 0.3540106050701505
      - from: 1
        to: 3
        weight: -0.4569397630250707
      - from: 3
        to: 1
        weight: 0.22080824710496477
      - from: 2
        to: 3
        weight: -0.10972593001546689
      - from: 3
        to: 2
        weight: 0.4426436354404662
      - from: 2
        to: 4
        weight: -0.338995474026309
      - from: 4
        to: 2
        weight: -0.863941049301241
      - from: 3
        to: 4
        weight: 0.8018279318868943
      - from: 4
        to: 3
        weight: -0.9577129588813053
      - from: 3
        to: 5
        weight: 0.9192809088485414
      - from: 5
        to: 3
        weight: 0.9574832796629336
      - from: 4
        to: 5
        weight: -0.9838522242258451
      - from: 5
        to: 4
        weight: 0.8635393100722623
      - from: 4
        to: 6
        weight: -0.9147716741972958
      - from: 6
        to: 4
        weight: -0.4419286467402405
      - from: 5
        to: 6
        weight: 0.540005217880302
      - from: 6
        to: 5
        weight: -0.22003065326920063
      - from: 5
        to: 7
        weight: 0.3283362908501416
      - from: 7
        to: 5
        weight: -0.35475606776440527
      - from: 6
        to: 7
        weight: 0.24736265337672433
      - from: 7
        to: 6
        weight: -0.5634490960628776
      - from: 6
        to: 8
        weight: 0.4669681235360257
      - from: 8
        to: 6
        weight: 0.925764979154796
      - from: 7
        to: 8
        weight: -0.8773723550806405
      - from: 8
        to: 7
        weight: 0.9884943073494046
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 9531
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
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8900175286136449
        w_xy: 0.19513920859436032
        w_out: 1.5959223427610532
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3529268529885087
        w_xy: -0.9526032692504175
        w_out: 1.3772727736169663
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9694096824721121
        w_xy: -0.40943071029788886
        w_out: -1.2860999219898122
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.13485468871139844
        w_xy: 0.8605003712388295
        w_out: -1.666585536359059
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9997457254908042
        w_xy: 0.6030033367222244
        w_out: 0.9111955637622958
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.09004167659887984
        w_xy: -0.7248526207748576
        w_out: 1.8715622270834793
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9794905293172067
        w_xy: -0.7660615180591493
        w_out: -0.4901809681595507
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3103815633147112
        w_xy: 0.5525243510730832
        w_out: -1.9818301834973322
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9096690900562072
        w_xy: 0.8903538407302497
        w_out: 0.04436120262672825
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.934451581157418
      - from: 1
        to: 0
        weight: 0.4529126974061599
      - from: 0
        to: 2
        weight: -0.9677267584469587
      - from: 2
        to: 0
        weight: 0.8930820098846335
      - from: 1
        to: 2
        weight: 0.2487264865926409
      - from: 2
        to: 1
        weight: 0.9368395418774552
      - from: 1
        to: 3
        weight: 0.1415559204643562
      - from: 3
        to: 1
        weight: -0.3465880436629009
      - from: 2
        to: 3
        weight: 0.990403491092936
      - from: 3
        to: 2
        weight: -0.24216730237708686
      - from: 2
        to: 4
        weight: 0.9995702674401635
      - from: 4
        to: 2
        weight: -0.9710482259857529
      - from: 3
        to: 4
        weight: -0.02593169021772985
      - from: 4
        to: 3
        weight: -0.9913159399384371
      - from: 3
        to: 5
        weight: 0.08330097493187641
      - from: 5
        to: 3
        weight: 0.1281472831805506
      - from: 4
        to: 5
        weight: -0.9962369172608312
      - from: 5
        to: 4
        weight: 0.019167247381256417
      - from: 4
        to: 6
        weight: -0.9808314161389644
      - from: 6
        to: 4
        weight: 0.9998754142165843
      - from: 5
        to: 6
        weight: -0.19817535617137544
      - from: 6
        to: 5
        weight: 0.9956276805732182
      - from: 5
        to: 7
        weight: -0.30394249891888253
      - from: 7
        to: 5
        weight: 0.0967782560709687
      - from: 6
        to: 7
        weight: 0.9516566643418881
      - from: 7
        to: 6
        weight: 0.20480274904288018
      - from: 6
        to: 8
        weight: 0.9124584673707946
      - from: 8
        to: 6
        weight: -0.9781048004730318
      - from: 7
        to: 8
        weight: 0.4122539157258297
      - from: 8
        to: 7
        weight: -0.9495565719994008
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 9540
  body:
    core:
      left:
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.14956261375089278
        w_xy: -0.4947291901420353
        w_out: 1.8895922231753133
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.24193280613129745
        w_xy: -0.5743047570908395
        w_out: 1.8195488691322594
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3321563296012
        w_xy: -0.6487845200149039
        w_out: 1.7333606645789954
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4194326311643951
        w_xy: -0.7175076202481917
        w_out: 1.6317923571416288
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5029873085139566
        w_xy: -0.7798642779718221
        w_out: 1.5157451620433222
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5820789813010928
        w_xy: -0.8353012027881881
        w_out: 1.3862487656248934
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6560058694002964
        w_xy: -0.8833265030646513
        w_out: 1.2444521889416413
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7241120198018414
        w_xy: -0.9235140504862064
        w_out: 1.0916135925037105
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7857931268804661
        w_xy: -0.9555072610904778
        w_out: 0.9290891126224321
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.997769270134359
      - from: 1
        to: 0
        weight: -0.946792653688367
      - from: 0
        to: 2
        weight: 0.01651198114808971
      - from: 2
        to: 0
        weight: -0.4840064523199833
      - from: 1
        to: 2
        weight: 0.9870613750988978
      - from: 2
        to: 1
        weight: -0.9123092319273296
      - from: 1
        to: 3
        weight: -0.07764049635921226
      - from: 3
        to: 1
        weight: -0.5641957644455287
      - from: 2
        to: 3
        weight: 0.9675952880655627
      - from: 3
        to: 2
        weight: -0.8697308936634036
      - from: 2
        to: 4
        weight: -0.1711040700241807
      - from: 4
        to: 2
        weight: -0.6393789696013776
      - from: 3
        to: 4
        weight: 0.9395437315539321
      - from: 4
        to: 3
        weight: -0.8194354363374299
      - from: 3
        to: 5
        weight: -0.26304943789699153
      - from: 5
        to: 3
        weight: -0.7088889674811235
      - from: 4
        to: 5
        weight: 0.9031556069230966
      - from: 5
        to: 4
        weight: -0.7618691313596724
      - from: 4
        to: 6
        weight: -0.3526607690623061
      - from: 6
        to: 4
        weight: -0.7721089961259248
      - from: 5
        to: 6
        weight: 0.8587537858708036
      - from: 6
        to: 5
        weight: -0.697542764345213
      - from: 5
        to: 7
        weight: -0.43914294250401104
      - from: 7
        to: 5
        weight: -0.8284781044511266
      - from: 6
        to: 7
        weight: 0.8067322455940571
      - from: 7
        to: 6
        weight: -0.6270271029150425
      - from: 6
        to: 8
        weight: -0.5217286022111218
      - from: 8
        to: 6
        weight: -0.8774961295632002
      - from: 7
        to: 8
        weight: 0.7475525730308746
      - from: 8
        to: 7
        weight: -0.5509478322770359
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 9691
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.8182590783520459
        w_xy: -0.9785767513161638
        w_out: -0.7970220558959457
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.13805585531797263
        w_xy: 0.263411462853819
        w_out: 1.9959016457027086
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.944270845468521
        w_xy: 0.7381454864741537
        w_out: -1.0247557512561345
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7238361491899076
        w_xy: -0.9371606270991544
        w_out: -1.0605462941955945
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.28358266203635324
        w_xy: 0.11725660002739444
        w_out: 1.9927792540087859
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9826788638613745
        w_xy: 0.8301335738713871
        w_out: -0.7583815208712195
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6133666188034734
        w_xy: -0.8749687473703462
        w_out: -1.300559460988375
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.42282277266071544
        w_xy: -0.03149770454239194
        w_out: 1.9454792759192183
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9993020406466694
        w_xy: 0.9037185704065211
        w_out: -0.47519485875722506
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.5017874396702978
      - from: 1
        to: 0
        weight: 0.28998752877118683
      - from: 0
        to: 2
        weight: 0.09281816134362161
      - from: 2
        to: 0
        weight: -0.36156728905019314
      - from: 1
        to: 2
        weight: -0.5406505339463783
      - from: 2
        to: 1
        weight: 0.7192070502857271
      - from: 1
        to: 3
        weight: 0.8435836939531381
      - from: 3
        to: 1
        weight: 0.9945995939191673
      - from: 2
        to: 3
        weight: 0.9952712474967392
      - from: 3
        to: 2
        weight: -0.9464504590858446
      - from: 2
        to: 4
        weight: -0.8628070309996326
      - from: 4
        to: 2
        weight: -0.5462627491210874
      - from: 3
        to: 4
        weight: -0.36779256228031915
      - from: 4
        to: 3
        weight: 0.14467441684159418
      - from: 3
        to: 5
        weight: -0.056048544456080714
      - from: 5
        to: 3
        weight: -0.49599318444736756
      - from: 4
        to: 5
        weight: -0.6595651624596801
      - from: 5
        to: 4
        weight: 0.8143975383258674
      - from: 4
        to: 6
        weight: 0.9139658617131127
      - from: 6
        to: 4
        weight: 0.9989851454728238
      - from: 5
        to: 6
        weight: 0.9698168042697827
      - from: 6
        to: 5
        weight: -0.8880233512521346
      - from: 5
        to: 7
        weight: -0.7781823040170955
      - from: 7
        to: 5
        weight: -0.4158398067300265
      - from: 6
        to: 7
        weight: -0.22564415375379662
      - from: 7
        to: 6
        weight: -0.003845957777232345
      - from: 6
        to: 8
        weight: -0.20367271954894176
      - from: 8
        to: 6
        weight: -0.6194234907879577
      - from: 7
        to: 8
        weight: -0.7638580023882645
      - from: 8
        to: 7
        weight: 0.8915337850156876
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 9773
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.666483867233156
        w_xy: 0.8122958828113823
        w_out: -1.3367414255725458
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9121030231755505
        w_xy: -0.8014941380067769
        w_out: -1.0140143681243732
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.11508475214869666
        w_xy: -0.32776382095759915
        w_out: 1.9497496176954783
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9816758991359588
        w_xy: 0.9996391679437485
        w_out: -0.1646794707476297
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.47837367121969787
        w_xy: -0.27655404511952936
        w_out: -1.8501949488306833
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6924817924528193
        w_xy: -0.8324522911575861
        w_out: 1.2831889281191133
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8970038455186522
        w_xy: 0.7798014251098264
        w_out: 1.0744610443560851
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.1502106738632399
        w_xy: 0.3610342552320537
        w_out: -1.9327393122281253
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9878116057605448
        w_xy: -0.9980596303694048
        w_out: 0.09394945245510912
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.666483867233156
      - from: 1
        to: 0
        weight: 0.9121030231755505
      - from: 0
        to: 2
        weight: -0.666483867233156
      - from: 2
        to: 0
        weight: 0.11508475214869666
      - from: 1
        to: 2
        weight: 0.9121030231755505
      - from: 2
        to: 1
        weight: 0.11508475214869666
      - from: 1
        to: 3
        weight: 0.9121030231755505
      - from: 3
        to: 1
        weight: -0.9816758991359588
      - from: 2
        to: 3
        weight: 0.11508475214869666
      - from: 3
        to: 2
        weight: -0.9816758991359588
      - from: 2
        to: 4
        weight: 0.11508475214869666
      - from: 4
        to: 2
        weight: 0.47837367121969787
      - from: 3
        to: 4
        weight: -0.9816758991359588
      - from: 4
        to: 3
        weight: 0.47837367121969787
      - from: 3
        to: 5
        weight: -0.9816758991359588
      - from: 5
        to: 3
        weight: 0.6924817924528193
      - from: 4
        to: 5
        weight: 0.47837367121969787
      - from: 5
        to: 4
        weight: 0.6924817924528193
      - from: 4
        to: 6
        weight: 0.47837367121969787
      - from: 6
        to: 4
        weight: -0.8970038455186522
      - from: 5
        to: 6
        weight: 0.6924817924528193
      - from: 6
        to: 5
        weight: -0.8970038455186522
      - from: 5
        to: 7
        weight: 0.6924817924528193
      - from: 7
        to: 5
        weight: -0.1502106738632399
      - from: 6
        to: 7
        weight: -0.8970038455186522
      - from: 7
        to: 6
        weight: -0.1502106738632399
      - from: 6
        to: 8
        weight: -0.8970038455186522
      - from: 8
        to: 6
        weight: 0.9878116057605448
      - from: 7
        to: 8
        weight: -0.1502106738632399
      - from: 8
        to: 7
        weight: 0.9878116057605448
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 10268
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.8010206460395359
        w_xy: -0.9753312923123103
        w_out: -0.8377186399592168
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.025547542552656326
        w_xy: -0.430249344353279
        w_out: -1.9449543114132468
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7693976198744854
        w_xy: 0.442763972150824
        w_out: -1.569766970560083
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9779162885668949
        w_xy: 0.9783074069794057
        w_out: 0.0018796739705661686
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.441077803225062
        w_xy: 0.7681955815756504
        w_out: 1.5720936514543595
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.43194538418497763
        w_xy: -0.027426557051340665
        w_out: 1.9440749544006266
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9757444999455356
        w_xy: -0.802144472333506
        w_out: 0.8343034813860719
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7758417753269214
        w_xy: -0.9654765992687148
        w_out: -0.9113650267398321
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.015399108190751448
        w_xy: -0.3929329679913514
        w_out: -1.962401028424286
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9322781056233895
      - from: 1
        to: 0
        weight: -0.24363461088782376
      - from: 0
        to: 2
        weight: 0.9951553340195655
      - from: 2
        to: 0
        weight: -0.9888345247692237
      - from: 1
        to: 2
        weight: 0.2928558486341873
      - from: 2
        to: 1
        weight: -0.912583928998233
      - from: 1
        to: 3
        weight: 0.5386839220324913
      - from: 3
        to: 1
        weight: -0.7290433502581208
      - from: 2
        to: 3
        weight: -0.5697779494984253
      - from: 3
        to: 2
        weight: -0.8859717066292183
      - from: 2
        to: 4
        weight: -0.3283665136852791
      - from: 4
        to: 2
        weight: 0.08641673279761262
      - from: 3
        to: 4
        weight: -0.9981331945127752
      - from: 4
        to: 3
        weight: -0.18408149009184874
      - from: 3
        to: 5
        weight: -0.9451395657639247
      - from: 5
        to: 3
        weight: 0.8360109224512032
      - from: 4
        to: 5
        weight: -0.6657221797694447
      - from: 5
        to: 4
        weight: 0.6581136351267277
      - from: 4
        to: 6
        weight: -0.8415375252716796
      - from: 6
        to: 4
        weight: 0.9484066839929737
      - from: 5
        to: 6
        weight: 0.1740950363958827
      - from: 6
        to: 5
        weight: 0.9987017088582663
      - from: 5
        to: 7
        weight: -0.09652474013509751
      - from: 7
        to: 5
        weight: 0.33793719100053665
      - from: 6
        to: 7
        weight: 0.881218910220337
      - from: 7
        to: 6
        weight: 0.5780902073842308
      - from: 6
        to: 8
        weight: 0.7220581516068514
      - from: 8
        to: 6
        weight: -0.5301043517382177
      - from: 7
        to: 8
        weight: 0.9166873195821433
      - from: 8
        to: 7
        weight: -0.2831353597195136
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 10334
  body:
    core:
      front:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.6110904939896551
        w_xy: -0.767656246088091
        w_out: -1.4409535958186366
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9135448034516787
        w_xy: -0.8041102720819997
        w_out: 1.0071811962090125
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.1793480812447478
        w_xy: 0.3876327292666637
        w_out: 1.9169486844881787
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9983049301857068
        w_xy: 0.98730598307521
        w_out: -0.10122885865310223
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.2924520730388852
        w_xy: 0.07896930890356464
        w_out: -1.9647895692583315
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8600917159580181
        w_xy: -0.9499849892607819
        w_out: -0.8273331406736099
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6989324900108629
        w_xy: -0.5279333988805583
        w_out: 1.5737908957957456
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5297753500360087
        w_xy: 0.7004830069386114
        w_out: 1.5711086795848372
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9493049807448908
        w_xy: 0.8589825410351724
        w_out: -0.831282975608881
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.6110904939896551
      - from: 1
        to: 0
        weight: 0.9135448034516787
      - from: 0
        to: 2
        weight: 0.6110904939896551
      - from: 2
        to: 0
        weight: -0.1793480812447478
      - from: 1
        to: 2
        weight: 0.9135448034516787
      - from: 2
        to: 1
        weight: -0.1793480812447478
      - from: 1
        to: 3
        weight: 0.9135448034516787
      - from: 3
        to: 1
        weight: -0.9983049301857068
      - from: 2
        to: 3
        weight: -0.1793480812447478
      - from: 3
        to: 2
        weight: -0.9983049301857068
      - from: 2
        to: 4
        weight: -0.1793480812447478
      - from: 4
        to: 2
        weight: -0.2924520730388852
      - from: 3
        to: 4
        weight: -0.9983049301857068
      - from: 4
        to: 3
        weight: -0.2924520730388852
      - from: 3
        to: 5
        weight: -0.9983049301857068
      - from: 5
        to: 3
        weight: 0.8600917159580181
      - from: 4
        to: 5
        weight: -0.2924520730388852
      - from: 5
        to: 4
        weight: 0.8600917159580181
      - from: 4
        to: 6
        weight: -0.2924520730388852
      - from: 6
        to: 4
        weight: 0.6989324900108629
      - from: 5
        to: 6
        weight: 0.8600917159580181
      - from: 6
        to: 5
        weight: 0.6989324900108629
      - from: 5
        to: 7
        weight: 0.8600917159580181
      - from: 7
        to: 5
        weight: -0.5297753500360087
      - from: 6
        to: 7
        weight: 0.6989324900108629
      - from: 7
        to: 6
        weight: -0.5297753500360087
      - from: 6
        to: 8
        weight: 0.6989324900108629
      - from: 8
        to: 6
        weight: -0.9493049807448908
      - from: 7
        to: 8
        weight: -0.5297753500360087
      - from: 8
        to: 7
        weight: -0.9493049807448908
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 10351
  body:
    core:
      back:
        type: hinge
        rotation: 1
      right:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            rotation: 1
            attachment:
              type: brick
              rotation: 1
              front:
                type: brick
                rotation: 1
                front:
                  type: brick
                  rotation: 1
              left:
                type: brick
                rotation: 1
              right:
                type: hinge
                rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.968632849720892
        w_xy: 0.513415104806739
        w_out: 1.1966068367995977
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6324943079999704
        w_xy: 0.09559360523952327
        w_out: -1.9138862324838242
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.897481002050274
        w_xy: -0.32736684642589997
        w_out: -1.498628961630239
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9996214468246624
        w_xy: -0.6909271960769564
        w_out: -0.8114482685535355
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.10471030556796762
        w_xy: 0.774175623313401
        w_out: -1.7597881127535426
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.3929118164576823
      - from: 1
        to: 0
        weight: 0.999554647320557
      - from: 1
        to: 2
        weight: 0.6324943079999704
      - from: 2
        to: 1
        weight: 0.897481002050274
      - from: 1
        to: 3
        weight: 0.6324943079999704
      - from: 3
        to: 1
        weight: 0.9996214468246624
      - from: 2
        to: 3
        weight: 0.897481002050274
      - from: 3
        to: 2
        weight: 0.9996214468246624
      - from: 3
        to: 4
        weight: 0.6306883519319917
      - from: 4
        to: 3
        weight: -0.852513614563762
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 10353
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
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.08603422004683385
        w_xy: -0.20506888491638914
        w_out: -1.9963774528315523
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.019774587606260854
        w_xy: -0.2695242085579829
        w_out: -1.984003550448468
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.04657210591700523
        w_xy: -0.3327929047018825
        w_out: -1.9628947252134434
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.11271375759337332
        w_xy: -0.394596421840641
        w_out: -1.9331439124238374
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.17835916722586345
        w_xy: -0.4546626591737982
        w_out: -1.8948820952396574
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2432193194099499
        w_xy: -0.5127271645792894
        w_out: -1.8482777280072664
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3070086559744437
        w_xy: -0.5685342989101763
        w_out: -1.7935359946096514
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9927573762204067
        w_xy: 0.985202063728225
        w_out: -0.05181413475611629
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.0882344286084411
        w_xy: 0.20290671558433787
        w_out: 1.9966383248693722
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.7077441970789937
      - from: 1
        to: 0
        weight: -0.6290911184006706
      - from: 0
        to: 2
        weight: -0.996445741568328
      - from: 2
        to: 0
        weight: 0.9923355973671595
      - from: 0
        to: 7
        weight: -0.43285540991438104
      - from: 7
        to: 0
        weight: 0.7935191502594977
      - from: 1
        to: 2
        weight: 0.6593359369683482
      - from: 2
        to: 1
        weight: -0.6792558979132738
      - from: 1
        to: 3
        weight: -0.9886659516262121
      - from: 3
        to: 1
        weight: 0.9983459548142621
      - from: 2
        to: 3
        weight: 0.6080248350046077
      - from: 3
        to: 2
        weight: -0.7264301344585236
      - from: 2
        to: 4
        weight: -0.97653338680532
      - from: 4
        to: 2
        weight: 0.9999609194744528
      - from: 3
        to: 4
        weight: 0.5540367972941407
      - from: 4
        to: 3
        weight: -0.7704061352040511
      - from: 3
        to: 5
        weight: -0.9601014628455993
      - from: 5
        to: 3
        weight: 0.9971733811831792
      - from: 4
        to: 5
        weight: 0.4976095156214305
      - from: 5
        to: 4
        weight: -0.8109902881103206
      - from: 4
        to: 6
        weight: -0.9394425241680394
      - from: 6
        to: 4
        weight: 0.9899956125656169
      - from: 5
        to: 6
        weight: 0.43899142096939664
      - from: 6
        to: 5
        weight: -0.8480039143415175
      - from: 7
        to: 8
        weight: -0.9591573758187988
      - from: 8
        to: 7
        weight: -0.07793226292158045
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 10700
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
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.184793085467523
        w_xy: -0.5041292625729128
        w_out: -1.8738168152908705
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6668958745304008
        w_xy: -0.8784206927573672
        w_out: -1.2411959234866925
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9563394697532007
        w_xy: -0.9989456370743757
        w_out: -0.2500066027131204
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9695066651409622
        w_xy: -0.8308857085814703
        w_out: 0.8134069923031501
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7025935966342053
        w_xy: -0.42279165047085204
        w_out: 1.6418358747338822
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.23270863837020442
        w_xy: 0.10744246226131478
        w_out: 1.9959556661589388
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.30440339443462755
        w_xy: 0.606637579321134
        w_out: 1.7734648887249638
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7535764928214648
        w_xy: 0.9305814893354679
        w_out: 1.038638784571467
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9850492797375675
        w_xy: 0.9856902087525974
        w_out: 0.0037608753779698506
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.929437508180579
      - from: 1
        to: 0
        weight: 0.8587425867523345
      - from: 0
        to: 2
        weight: -0.5395987340727663
      - from: 2
        to: 0
        weight: -0.7771409759857638
      - from: 1
        to: 2
        weight: -0.6041601955401352
      - from: 2
        to: 1
        weight: 0.46942263228234865
      - from: 1
        to: 3
        weight: -0.8975294008873346
      - from: 3
        to: 1
        weight: -0.9906966389079609
      - from: 2
        to: 3
        weight: -0.10434736593463627
      - from: 3
        to: 2
        weight: -0.05550857629756461
      - from: 2
        to: 4
        weight: -0.9961732773247951
      - from: 4
        to: 2
        weight: -0.9180504777050911
      - from: 3
        to: 4
        weight: 0.42561031861461096
      - from: 4
        to: 3
        weight: -0.5644039418484156
      - from: 3
        to: 5
        weight: -0.807033186483157
      - from: 5
        to: 3
        weight: -0.5801892031778129
      - from: 4
        to: 5
        weight: 0.8326136650041724
      - from: 5
        to: 4
        weight: -0.9102489533792376
      - from: 4
        to: 6
        weight: -0.3847497084230592
      - from: 6
        to: 4
        weight: -0.07471737889617432
      - from: 5
        to: 6
        weight: 0.9990836933658032
      - from: 6
        to: 5
        weight: -0.9931326297911339
      - from: 5
        to: 7
        weight: 0.14868390789091032
      - from: 7
        to: 5
        weight: 0.45233950916189847
      - from: 6
        to: 7
        weight: 0.8769289659090517
      - from: 7
        to: 6
        weight: -0.7891107499697324
      - from: 6
        to: 8
        weight: 0.6391643092799496
      - from: 8
        to: 6
        weight: 0.8487202774456317
      - from: 7
        to: 8
        weight: 0.5014386967592038
      - from: 8
        to: 7
        weight: -0.35712308606433213
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 10749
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.4122136426127169
        w_xy: 0.7395023813703502
        w_out: 1.9586397929726247
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.42652678488798756
        w_xy: 0.7287973897343483
        w_out: 1.9647759127052227
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4407338975817383
        w_xy: 0.7179112275717009
        w_out: 1.9704236120731775
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.45483144897153777
        w_xy: 0.70684660105529
        w_out: 1.97558148712433
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4688159345706171
        w_xy: 0.6956062607221521
        w_out: 1.9802482556711307
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4826838779990434
        w_xy: 0.684193000789729
        w_out: 1.9844227576093758
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.49643183184790735
        w_xy: 0.6726096584612572
        w_out: 1.9881039552065964
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.510056378536309
        w_xy: 0.6608591132204717
        w_out: 1.9912909333600264
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5235541311609285
        w_xy: 0.6489442861158004
        w_out: 1.993982899824086
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.8345733275446922
      - from: 1
        to: 0
        weight: -0.9604748795900713
      - from: 0
        to: 2
        weight: -0.6757595196671997
      - from: 2
        to: 0
        weight: -0.13885378944916832
      - from: 1
        to: 2
        weight: 0.8257840478794043
      - from: 2
        to: 1
        weight: -0.9559667150917601
      - from: 1
        to: 3
        weight: -0.6872971378014339
      - from: 3
        to: 1
        weight: -0.15444999618711527
      - from: 2
        to: 3
        weight: 0.8167894879360078
      - from: 3
        to: 2
        weight: -0.9512209084233916
      - from: 2
        to: 4
        weight: -0.6986639018873807
      - from: 4
        to: 2
        weight: -0.1700078084583095
      - from: 3
        to: 4
        weight: 0.8075918836571455
      - from: 4
        to: 3
        weight: -0.9462386393371238
      - from: 3
        to: 5
        weight: -0.709856986280129
      - from: 5
        to: 3
        weight: -0.18552335877216725
      - from: 4
        to: 5
        weight: 0.798193521459913
      - from: 5
        to: 4
        weight: -0.9410211463669129
      - from: 4
        to: 6
        weight: -0.7208736085095121
      - from: 6
        to: 4
        weight: -0.20099279014393281
      - from: 5
        to: 6
        weight: 0.7885967376674813
      - from: 6
        to: 5
        weight: -0.9355697265206276
      - from: 5
        to: 7
        weight: -0.7317110299717985
      - from: 7
        to: 5
        weight: -0.21641225705348263
      - from: 6
        to: 7
        weight: 0.7788039179283156
      - from: 7
        to: 6
        weight: -0.9298857349576282
      - from: 6
        to: 8
        weight: -0.7423665566104763
      - from: 8
        to: 6
        weight: -0.23177792640127542
      - from: 7
        to: 8
        weight: 0.7688174966231289
      - from: 8
        to: 7
        weight: -0.9239705846518899
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 10874
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.22381719836339942
        w_xy: 0.9999699510104773
        w_out: -1.251994482636132
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.507901710358014
        w_xy: -0.7205308525855143
        w_out: 1.9815568338197929
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9611734361471386
        w_xy: 0.04607480102445092
        w_out: -1.6247693914411945
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8875006170638594
        w_xy: 0.6536408594093223
        w_out: 0.3772338953840411
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3272729358244635
        w_xy: -0.9950106977278816
        w_out: 1.0771127086770962
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.41237573410596695
        w_xy: 0.7908853740503836
        w_out: -1.940953328380956
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9259474699963376
        w_xy: -0.15317260631516086
        w_out: 1.7407042325574404
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9318866082685197
        w_xy: -0.5685140482195201
        w_out: -0.5861480730064225
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.4269371324783662
        w_xy: 0.9785239905955154
        w_out: -0.8897523080373324
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.36859195250895266
      - from: 1
        to: 0
        weight: -0.6322948371941719
      - from: 0
        to: 2
        weight: -0.5048933978764054
      - from: 2
        to: 0
        weight: 0.9997130572622639
      - from: 1
        to: 2
        weight: -0.3718327778199282
      - from: 2
        to: 1
        weight: 0.9918436550583056
      - from: 1
        to: 3
        weight: -0.22721603538300697
      - from: 3
        to: 1
        weight: -0.7092004061954478
      - from: 2
        to: 3
        weight: 0.9084074572543839
      - from: 3
        to: 2
        weight: -0.8076335801524647
      - from: 2
        to: 4
        weight: 0.8347587194482788
      - from: 4
        to: 2
        weight: 0.029882497709121027
      - from: 3
        to: 4
        weight: -0.9469655081390561
      - from: 4
        to: 3
        weight: 0.18065418463052418
      - from: 3
        to: 5
        weight: -0.9846612555906455
      - from: 5
        to: 3
        weight: 0.6658179059261595
      - from: 4
        to: 5
        weight: 0.46636823290856544
      - from: 5
        to: 4
        weight: 0.5453653357215551
      - from: 4
        to: 6
        weight: 0.5947425090511281
      - from: 6
        to: 4
        weight: -0.9964966597616547
      - from: 5
        to: 6
        weight: 0.26990630824600265
      - from: 6
        to: 5
        weight: -0.9723989729712764
      - from: 5
        to: 7
        weight: 0.12123219051645658
      - from: 7
        to: 5
        weight: 0.7808656019674893
      - from: 6
        to: 7
        weight: -0.8582099927287585
      - from: 7
        to: 6
        weight: 0.8663338842504829
      - from: 6
        to: 8
        weight: -0.7707437117926691
      - from: 8
        to: 6
        weight: -0.1371402442677238
      - from: 7
        to: 8
        weight: 0.9760168271985106
      - from: 8
        to: 7
        weight: -0.28531818081666716
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11108
  body:
    core:
      back:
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
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.7891653274915501
        w_xy: 0.856061981438952
        w_out: 1.1330305927508966
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8270683092703128
        w_xy: -0.7550423623710081
        w_out: 1.2199055781314307
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2805816438186685
        w_xy: -0.3917687402645779
        w_out: -1.8831791182173758
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9996045367920614
        w_xy: 0.9959501408922665
        w_out: -0.06189461068929948
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3340986091175796
        w_xy: -0.22066433900114557
        w_out: 1.9212395646775167
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7941594732701426
        w_xy: -0.8602584681168252
        w_out: -1.119520617133708
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8224458783966876
        w_xy: 0.749657429078124
        w_out: -1.2328201040020994
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.2884182306567008
        w_xy: 0.39927654860685363
        w_out: 1.8776105871780702
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9998010067961945
        w_xy: -0.9951819348759894
        w_out: 0.07823335678080523
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7891653274915501
      - from: 1
        to: 0
        weight: 0.8270683092703128
      - from: 0
        to: 2
        weight: -0.7891653274915501
      - from: 2
        to: 0
        weight: 0.2805816438186685
      - from: 1
        to: 2
        weight: 0.8270683092703128
      - from: 2
        to: 1
        weight: 0.2805816438186685
      - from: 1
        to: 3
        weight: 0.8270683092703128
      - from: 3
        to: 1
        weight: -0.9996045367920614
      - from: 2
        to: 3
        weight: 0.2805816438186685
      - from: 3
        to: 2
        weight: -0.9996045367920614
      - from: 2
        to: 4
        weight: 0.2805816438186685
      - from: 4
        to: 2
        weight: 0.3340986091175796
      - from: 3
        to: 4
        weight: -0.9996045367920614
      - from: 4
        to: 3
        weight: 0.3340986091175796
      - from: 3
        to: 5
        weight: -0.9996045367920614
      - from: 5
        to: 3
        weight: 0.7941594732701426
      - from: 4
        to: 5
        weight: 0.3340986091175796
      - from: 5
        to: 4
        weight: 0.7941594732701426
      - from: 4
        to: 6
        weight: 0.3340986091175796
      - from: 6
        to: 4
        weight: -0.8224458783966876
      - from: 5
        to: 6
        weight: 0.7941594732701426
      - from: 6
        to: 5
        weight: -0.8224458783966876
      - from: 5
        to: 7
        weight: 0.7941594732701426
      - from: 7
        to: 5
        weight: -0.2884182306567008
      - from: 6
        to: 7
        weight: -0.8224458783966876
      - from: 7
        to: 6
        weight: -0.2884182306567008
      - from: 6
        to: 8
        weight: -0.8224458783966876
      - from: 8
        to: 6
        weight: 0.9998010067961945
      - from: 7
        to: 8
        weight: -0.2884182306567008
      - from: 8
        to: 7
        weight: 0.9998010067961945
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11210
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.5374937439160276
        w_xy: -0.9343945953986857
        w_out: 1.2634668300135554
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8229115516971711
        w_xy: -0.9993940573990264
        w_out: 0.5618022516177824
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9790150912771186
        w_xy: -0.907346372703415
        w_out: -0.2281452617931894
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9812738831131231
        w_xy: -0.6727161322651296
        w_out: -0.9822414889857218
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8293329753118863
        w_xy: -0.33237368719003607
        w_out: -1.581985964664885
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5470687216098701
        w_xy: 0.060198745469590684
        w_out: -1.933133422957075
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.17883679465689178
        w_xy: 0.44331140483891096
        w_out: -1.9805037214689618
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.2174979693273668
        w_xy: 0.756761061199271
        w_out: -1.7166529794166352
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5796545878222239
        w_xy: 0.9512914939440209
        w_out: -1.1830433266638343
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7262948832540639
      - from: 1
        to: 0
        weight: 0.7136517562214727
      - from: 0
        to: 2
        weight: -0.8124241997739803
      - from: 2
        to: 0
        weight: -0.8331257670639086
      - from: 1
        to: 2
        weight: -0.4021481875535703
      - from: 2
        to: 1
        weight: 0.38540171683341223
      - from: 1
        to: 3
        weight: -0.9751400570546525
      - from: 3
        to: 1
        weight: -0.9825651758616853
      - from: 2
        to: 3
        weight: -0.014806974198444914
      - from: 3
        to: 2
        weight: -0.003411260179004422
      - from: 2
        to: 4
        weight: -0.9846200986372371
      - from: 4
        to: 2
        weight: -0.9776019682245776
      - from: 3
        to: 4
        weight: 0.37486104211478377
      - from: 4
        to: 3
        weight: -0.39168818369602165
      - from: 3
        to: 5
        weight: -0.8393746083581429
      - from: 5
        to: 3
        weight: -0.8190160743433812
      - from: 4
        to: 5
        weight: 0.7056225073676504
      - from: 5
        to: 4
        weight: -0.7184142993124272
      - from: 4
        to: 6
        weight: -0.5622278062033799
      - from: 6
        to: 4
        weight: -0.531728056788867
      - from: 5
        to: 6
        weight: 0.9255007823452641
      - from: 6
        to: 5
        weight: -0.9322470922026386
      - from: 5
        to: 7
        weight: -0.1967311963789961
      - from: 7
        to: 5
        weight: -0.16088303434860768
      - from: 6
        to: 7
        weight: 0.9999436746966599
      - from: 7
        to: 6
        weight: -0.9995843713742131
      - from: 6
        to: 8
        weight: 0.1996802191005374
      - from: 8
        to: 6
        weight: 0.23524352875039084
      - from: 7
        to: 8
        weight: 0.9172530521895859
      - from: 8
        to: 7
        weight: -0.9098445974615007
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11312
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.6577855172405525
        w_xy: 0.8978223273930753
        w_out: -1.217460773152254
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9241005365470158
        w_xy: -0.7045231341279602
        w_out: -1.113691162392983
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.06631873045117563
        w_xy: -0.4468951632140664
        w_out: 1.930274268270045
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9665475700164222
        w_xy: 0.9905565642194601
        w_out: -0.12177302567245753
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5523161073261386
        w_xy: -0.1871065335723076
        w_out: -1.8523339388755438
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6130398937706496
        w_xy: -0.8707997890390994
        w_out: 1.3073518231714965
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9446897959045346
        w_xy: 0.7444583938843377
        w_out: 1.0155687261381738
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.008395035339773637
        w_xy: 0.39431222441279346
        w_out: -1.9573624523798772
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.950063004101071
        w_xy: -0.9968363280392766
        w_out: 0.23723314390207034
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.6577855172405525
      - from: 1
        to: 0
        weight: 0.9241005365470158
      - from: 0
        to: 2
        weight: -0.6577855172405525
      - from: 2
        to: 0
        weight: 0.06631873045117563
      - from: 1
        to: 2
        weight: 0.9241005365470158
      - from: 2
        to: 1
        weight: 0.06631873045117563
      - from: 1
        to: 3
        weight: 0.9241005365470158
      - from: 3
        to: 1
        weight: -0.9665475700164222
      - from: 2
        to: 3
        weight: 0.06631873045117563
      - from: 3
        to: 2
        weight: -0.9665475700164222
      - from: 2
        to: 4
        weight: 0.06631873045117563
      - from: 4
        to: 2
        weight: 0.5523161073261386
      - from: 3
        to: 4
        weight: -0.9665475700164222
      - from: 4
        to: 3
        weight: 0.5523161073261386
      - from: 3
        to: 5
        weight: -0.9665475700164222
      - from: 5
        to: 3
        weight: 0.6130398937706496
      - from: 4
        to: 5
        weight: 0.5523161073261386
      - from: 5
        to: 4
        weight: 0.6130398937706496
      - from: 4
        to: 6
        weight: 0.5523161073261386
      - from: 6
        to: 4
        weight: -0.9446897959045346
      - from: 5
        to: 6
        weight: 0.6130398937706496
      - from: 6
        to: 5
        weight: -0.9446897959045346
      - from: 5
        to: 7
        weight: 0.6130398937706496
      - from: 7
        to: 5
        weight: -0.008395035339773637
      - from: 6
        to: 7
        weight: -0.9446897959045346
      - from: 7
        to: 6
        weight: -0.008395035339773637
      - from: 6
        to: 8
        weight: -0.9446897959045346
      - from: 8
        to: 6
        weight: 0.950063004101071
      - from: 7
        to: 8
        weight: -0.008395035339773637
      - from: 8
        to: 7
        weight: 0.950063004101071
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11328
  body:
    core:
      left:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            rotation: 1
      back:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            rotation: 1
      right:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: brick
            rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.7567826807524332
        w_xy: -0.8734611962428148
        w_out: 1.146512858991073
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8857197055567813
        w_xy: -0.9613685017804586
        w_out: 0.7433443704106024
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9681435186871129
        w_xy: -0.9987899297436198
        w_out: 0.3011394532278559
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.594833693313562
        w_xy: 0.7452755812463877
        w_out: -1.4782803699632008
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6015224258599633
        w_xy: -0.7508148109829675
        w_out: 1.4669850621049565
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6081692515687993
        w_xy: 0.7563017329867465
        w_out: -1.455587552396763
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3885403408854181
        w_xy: -0.5670634348277549
        w_out: 1.7542134639914304
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.16857312318483078
        w_xy: -0.36466333331835454
        w_out: 1.92683242922198
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.5613115995486356
      - from: 1
        to: 0
        weight: -0.5639851441052524
      - from: 0
        to: 2
        weight: -0.8872163664166972
      - from: 2
        to: 0
        weight: -0.8842137810994205
      - from: 0
        to: 3
        weight: -0.25617806263886556
      - from: 3
        to: 0
        weight: 0.9445986089083486
      - from: 0
        to: 6
        weight: -0.5854848250175686
      - from: 6
        to: 0
        weight: -0.5907160639437978
      - from: 1
        to: 2
        weight: 0.3581677589770341
      - from: 2
        to: 1
        weight: -0.36118534115725065
      - from: 3
        to: 4
        weight: 0.9881351056348057
      - from: 4
        to: 3
        weight: 0.42822672372047405
      - from: 3
        to: 5
        weight: -0.32277862231767707
      - from: 5
        to: 3
        weight: 0.9988154376309616
      - from: 3
        to: 6
        weight: -0.8433410216549098
      - from: 6
        to: 3
        weight: 0.032629414493413444
      - from: 4
        to: 5
        weight: -0.986818745145403
      - from: 5
        to: 4
        weight: -0.42066916905406154
      - from: 6
        to: 7
        weight: -0.9603343876967891
      - from: 7
        to: 6
        weight: 0.9594275593830538
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11355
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
      right:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.13314339294347186
        w_xy: 0.5150520215608765
        w_out: 1.8873005465814905
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.08979581407784142
        w_xy: 0.31229838777470176
        w_out: 1.9870527923939354
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.30826987550348267
        w_xy: 0.09401554714266303
        w_out: 1.9879977595437757
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5114150500426002
        w_xy: -0.12894226760214306
        w_out: 1.890088459026562
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6891298336252047
        w_xy: -0.3454883581013126
        w_out: 1.698193483955117
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9930793289894176
        w_xy: 0.9582978437213449
        w_out: -0.17188173096531706
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.558379550681511
        w_xy: 0.18385098205636027
        w_out: -1.8508300659128294
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.48262651117730143
        w_xy: -0.7902271259924241
        w_out: -1.5200882225967254
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9995813502112402
        w_xy: -0.9062514759177127
        w_out: 0.4612137814330831
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9529418057110359
      - from: 1
        to: 0
        weight: -0.9652555063722518
      - from: 0
        to: 2
        weight: 0.4639596984279625
      - from: 2
        to: 0
        weight: -0.6149272914883807
      - from: 0
        to: 5
        weight: -0.9799362878240255
      - from: 5
        to: 0
        weight: 0.18378140314222216
      - from: 1
        to: 2
        weight: 0.9964283642353179
      - from: 2
        to: 1
        weight: -0.8833502668357108
      - from: 1
        to: 3
        weight: 0.256116966913361
      - from: 3
        to: 1
        weight: -0.7743901358324884
      - from: 2
        to: 3
        weight: 0.990366981492419
      - from: 3
        to: 2
        weight: -0.7575199558033242
      - from: 2
        to: 4
        weight: 0.035538680200176816
      - from: 4
        to: 2
        weight: -0.8953460103378177
      - from: 3
        to: 4
        weight: 0.9350590630293131
      - from: 4
        to: 3
        weight: -0.5940215537911464
      - from: 5
        to: 6
        weight: -0.992339447210827
      - from: 6
        to: 5
        weight: -0.7406289861006303
      - from: 5
        to: 7
        weight: -0.9339693270771807
      - from: 7
        to: 5
        weight: 0.02050010698074407
      - from: 6
        to: 7
        weight: -0.3437021525437752
      - from: 7
        to: 6
        weight: 0.2590865511196268
      - from: 6
        to: 8
        weight: -0.10906420861707875
      - from: 8
        to: 6
        weight: 0.8986068453861229
      - from: 7
        to: 8
        weight: 0.6781378758246103
      - from: 8
        to: 7
        weight: 0.9774776671005372
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11377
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9985498444804829
        w_xy: -0.9997085200991319
        w_out: -0.029714805826402017
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6459811288443964
        w_xy: 0.584530818610348
        w_out: -1.5759234139283234
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.21827024607286544
        w_xy: 0.29365465561848114
        w_out: 1.9332702405508018
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9096294187793365
        w_xy: -0.9392358193065988
        w_out: -0.7592706955481207
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8804697107035856
        w_xy: 0.8408468261966857
        w_out: -1.0161483511470208
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.1538885720741582
        w_xy: -0.07642175112547855
        w_out: 1.9866747046620596
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6945879444167724
        w_xy: -0.7485371121583401
        w_out: -1.383552927268631
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9928802672306922
        w_xy: 0.9805785618870453
        w_out: -0.3154832808567143
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5047105824109778
        w_xy: -0.4359022039639206
        w_out: 1.764624690358003
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9927912856810134
      - from: 1
        to: 0
        weight: -0.7683849586992625
      - from: 0
        to: 2
        weight: 0.9570487118741612
      - from: 2
        to: 0
        weight: 0.12762116154448874
      - from: 1
        to: 2
        weight: -0.5040675509275592
      - from: 2
        to: 1
        weight: -0.04601947617638469
      - from: 1
        to: 3
        weight: -0.34693026060537163
      - from: 3
        to: 1
        weight: 0.7134288309311643
      - from: 2
        to: 3
        weight: -0.3839288767873189
      - from: 3
        to: 2
        weight: 0.8239718122255795
      - from: 2
        to: 4
        weight: -0.5379921909741263
      - from: 4
        to: 2
        weight: -0.989370734147678
      - from: 3
        to: 4
        weight: 0.9678146426306938
      - from: 4
        to: 3
        weight: -0.9492547911891566
      - from: 3
        to: 5
        weight: 0.9967701893207561
      - from: 5
        to: 3
        weight: 0.4816305363571879
      - from: 4
        to: 5
        weight: -0.7850929211649141
      - from: 5
        to: 4
        weight: 0.32263157010634685
      - from: 4
        to: 6
        weight: -0.66600496668159
      - from: 6
        to: 4
        weight: 0.40760996017287815
      - from: 5
        to: 6
        weight: -0.01950212716279346
      - from: 6
        to: 5
        weight: 0.5595486206597688
      - from: 5
        to: 7
        weight: -0.1923038284079646
      - from: 7
        to: 5
        weight: -0.9739819717615006
      - from: 6
        to: 7
        weight: 0.8086495101598624
      - from: 7
        to: 6
        weight: -0.998509476631246
      - from: 6
        to: 8
        weight: 0.8982884612023065
      - from: 8
        to: 6
        weight: 0.7688613450212197
      - from: 7
        to: 8
        weight: -0.9572643554259587
      - from: 8
        to: 7
        weight: 0.6465494194266347
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11622
  body:
    core:
      front:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.6167478244093944
        w_xy: -0.136196570134744
        w_out: -1.8416443540528986
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3121450945949219
        w_xy: 0.208981316135276
        w_out: -1.9971428719247621
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.029699868384688917
        w_xy: 0.5292255063856056
        w_out: -1.914360981780481
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.36800132085425336
        w_xy: 0.7863274591090929
        w_out: -1.603175444485399
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6623962976698642
        w_xy: 0.9496121740051051
        w_out: -1.100714007802466
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.877760343701318
        w_xy: 0.9995980461092837
        w_out: -0.46692567078841957
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9883982352959744
        w_xy: 0.9303212286846412
        w_out: 0.22257187006513476
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9811096940351883
        w_xy: 0.7500471836338093
        w_out: 0.8855142171177901
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8567643204917965
        w_xy: 0.48028452389244175
        w_out: 1.442805290080295
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.10855014268879268
      - from: 1
        to: 0
        weight: -0.7664463454930159
      - from: 0
        to: 2
        weight: -0.43233035679632803
      - from: 2
        to: 0
        weight: 0.8828873167424914
      - from: 1
        to: 2
        weight: 0.23613835651070506
      - from: 2
        to: 1
        weight: -0.5021954832057594
      - from: 1
        to: 3
        weight: -0.7133240947816423
      - from: 3
        to: 1
        weight: 0.6704546643727736
      - from: 2
        to: 3
        weight: 0.552653035635225
      - from: 3
        to: 2
        weight: -0.17802735294317415
      - from: 2
        to: 4
        weight: -0.9092106735638165
      - from: 4
        to: 2
        weight: 0.3780296322745547
      - from: 3
        to: 4
        weight: 0.8032303235626845
      - from: 4
        to: 3
        weight: 0.1673813359663015
      - from: 3
        to: 5
        weight: -0.996618738707844
      - from: 5
        to: 3
        weight: 0.04050164019943802
      - from: 4
        to: 5
        weight: 0.9579736819701218
      - from: 5
        to: 4
        weight: 0.4928196494013838
      - from: 4
        to: 6
        weight: -0.9651195774164514
      - from: 6
        to: 4
        weight: -0.3018586287686896
      - from: 5
        to: 6
        weight: 0.9984205806612952
      - from: 6
        to: 5
        weight: 0.7594593316576376
      - from: 5
        to: 7
        weight: -0.8184713750003627
      - from: 7
        to: 5
        weight: -0.6082039494638009
      - from: 6
        to: 7
        weight: 0.9197452739879595
      - from: 7
        to: 6
        weight: 0.9354874297538441
      - from: 6
        to: 8
        weight: -0.5741708233576703
      - from: 8
        to: 6
        weight: -0.8419840634966617
      - from: 7
        to: 8
        weight: 0.7313345636849605
      - from: 8
        to: 7
        weight: 0.9999019174322384
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11818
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.3584590668559183
        w_xy: -0.8734822638703456
        w_out: 1.5108901581699412
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.26042609457385446
        w_xy: -0.8187074416651108
        w_out: 1.6377937881240852
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.15962449078277774
        w_xy: -0.7552288095618443
        w_out: 1.7472857700846347
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.05712589347223551
        w_xy: -0.6837212190621889
        w_out: 1.838202077260281
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.0459800183584065
        w_xy: -0.6049448788100411
        w_out: 1.9095761638325572
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.14859710925188246
        w_xy: -0.5197372726917356
        w_out: 1.9606492404591964
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.24963444048457678
        w_xy: -0.42900425641075884
        w_out: 1.9908783410851185
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3480178680107636
        w_xy: -0.3337104271907298
        w_out: 1.9999420953014972
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.4427014618599496
        w_xy: -0.2348688689878646
        w_out: 1.9877441448860338
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.7962256316814985
      - from: 1
        to: 0
        weight: 0.999806249618227
      - from: 0
        to: 2
        weight: -0.803358895756775
      - from: 2
        to: 0
        weight: 0.3949261435515118
      - from: 1
        to: 2
        weight: -0.8542903050077256
      - from: 2
        to: 1
        weight: 0.9924648211554865
      - from: 1
        to: 3
        weight: -0.7377701983135752
      - from: 3
        to: 1
        weight: 0.48742712038025193
      - from: 2
        to: 3
        weight: -0.9032728813184482
      - from: 3
        to: 2
        weight: 0.9745723402725406
      - from: 2
        to: 4
        weight: -0.6643381477655173
      - from: 4
        to: 2
        weight: 0.5747461814488193
      - from: 3
        to: 4
        weight: -0.9426526190021601
      - from: 4
        to: 3
        weight: 0.9463190247984742
      - from: 3
        to: 5
        weight: -0.5838434119994034
      - from: 5
        to: 3
        weight: 0.655955023838081
      - from: 4
        to: 5
        weight: -0.972010865762338
      - from: 5
        to: 4
        weight: 0.908005240253814
      - from: 4
        to: 6
        weight: -0.49714174343941414
      - from: 6
        to: 4
        weight: 0.7301903033420052
      - from: 5
        to: 6
        weight: -0.9910355093770392
      - from: 6
        to: 5
        weight: 0.8600383066165899
      - from: 5
        to: 7
        weight: -0.4051548814060725
      - from: 7
        to: 5
        weight: 0.7966628128181522
      - from: 6
        to: 7
        weight: -0.9995242958139027
      - from: 7
        to: 6
        weight: 0.802928168038427
      - from: 6
        to: 8
        weight: -0.3088607529579467
      - from: 8
        to: 6
        weight: 0.8546658723751721
      - from: 7
        to: 8
        weight: -0.9973869794251533
      - from: 8
        to: 7
        weight: 0.7372819715466248
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 11941
  body:
    core:
      right:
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9826178536727923
        w_xy: -0.8787520578937713
        w_out: 0.6710058990915454
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9380444753654464
        w_xy: -0.9990747364214059
        w_out: -0.394274793588182
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6259638489686407
        w_xy: -0.8344858351738135
        w_out: -1.3471179976480596
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.13537370512507166
        w_xy: -0.43192206684967377
        w_out: -1.9157962309988201
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3938216949432351
        w_xy: 0.093815267895243
        w_out: -1.9381364269606842
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8107088189981362
        w_xy: 0.5927987921306361
        w_out: -1.4077677102708253
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.99640169707919
        w_xy: 0.9227306586694767
        w_out: -0.4759382142538014
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8979452805615191
        w_xy: 0.9895224015672882
        w_out: 0.591617172485025
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5434169215654824
        w_xy: 0.7741266560061829
        w_out: 1.4904578704322768
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.4088207977012984
      - from: 1
        to: 0
        weight: 0.2513079393153761
      - from: 0
        to: 2
        weight: -0.5156363560646264
      - from: 2
        to: 0
        weight: -0.9488131541979163
      - from: 1
        to: 2
        weight: 0.8201869953657104
      - from: 2
        to: 1
        weight: -0.28263970023902363
      - from: 1
        to: 3
        weight: -0.001173960048693818
      - from: 3
        to: 1
        weight: -0.9760637681592922
      - from: 2
        to: 3
        weight: 0.997656003919161
      - from: 3
        to: 2
        weight: -0.735985438287298
      - from: 2
        to: 4
        weight: 0.5136232205432797
      - from: 4
        to: 2
        weight: -0.724964965395625
      - from: 3
        to: 4
        weight: 0.890618020366112
      - from: 4
        to: 3
        weight: -0.9794462035005177
      - from: 3
        to: 5
        weight: 0.8819476720795749
      - from: 5
        to: 3
        weight: -0.2671239580273181
      - from: 4
        to: 5
        weight: 0.5295976490012219
      - from: 5
        to: 4
        weight: -0.9435929644944603
      - from: 4
        to: 6
        weight: 0.9987623062108915
      - from: 6
        to: 4
        weight: 0.26689424220043856
      - from: 5
        to: 6
        weight: 0.017549033880862402
      - from: 6
        to: 5
        weight: -0.6386501845578919
      - from: 5
        to: 7
        weight: 0.8307544579904289
      - from: 7
        to: 5
        weight: 0.7248007588812596
      - from: 6
        to: 7
        weight: -0.49950413473710403
      - from: 7
        to: 6
        weight: -0.1515800558126774
      - from: 6
        to: 8
        weight: 0.4258358398317979
      - from: 8
        to: 6
        weight: 0.9760118986227945
      - from: 7
        to: 8
        weight: -0.8741109908379838
      - from: 8
        to: 7
        weight: 0.3787169823814721
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 12489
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9972444923613768
        w_xy: -0.930174660216965
        w_out: 0.446369934854012
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.23072019935998245
        w_xy: -0.06878259912535702
        w_out: -1.9932813363934125
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.857765825449077
        w_xy: 0.9717562177025288
        w_out: 0.7586403952018229
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7492705221685044
        w_xy: -0.5186790196877035
        w_out: 1.5346559048876367
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4048048195265414
        w_xy: -0.6581960767954761
        w_out: -1.6863951404586148
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9939896093739623
        w_xy: 0.9165822445158877
        w_out: -0.5151693288052792
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.19609768499948813
        w_xy: 0.10408911114965252
        w_out: 1.997833546871188
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.87544149887393
        w_xy: -0.9795078596268022
        w_out: -0.6925929763732621
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7253335887537408
        w_xy: 0.48805865428159906
        w_out: -1.5791361578894725
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9972444923613768
      - from: 1
        to: 0
        weight: -0.23072019935998245
      - from: 0
        to: 2
        weight: 0.9972444923613768
      - from: 2
        to: 0
        weight: -0.857765825449077
      - from: 1
        to: 2
        weight: -0.23072019935998245
      - from: 2
        to: 1
        weight: -0.857765825449077
      - from: 1
        to: 3
        weight: -0.23072019935998245
      - from: 3
        to: 1
        weight: 0.7492705221685044
      - from: 2
        to: 3
        weight: -0.857765825449077
      - from: 3
        to: 2
        weight: 0.7492705221685044
      - from: 2
        to: 4
        weight: -0.857765825449077
      - from: 4
        to: 2
        weight: 0.4048048195265414
      - from: 3
        to: 4
        weight: 0.7492705221685044
      - from: 4
        to: 3
        weight: 0.4048048195265414
      - from: 3
        to: 5
        weight: 0.7492705221685044
      - from: 5
        to: 3
        weight: -0.9939896093739623
      - from: 4
        to: 5
        weight: 0.4048048195265414
      - from: 5
        to: 4
        weight: -0.9939896093739623
      - from: 4
        to: 6
        weight: 0.4048048195265414
      - from: 6
        to: 4
        weight: 0.19609768499948813
      - from: 5
        to: 6
        weight: -0.9939896093739623
      - from: 6
        to: 5
        weight: 0.19609768499948813
      - from: 5
        to: 7
        weight: -0.9939896093739623
      - from: 7
        to: 5
        weight: 0.87544149887393
      - from: 6
        to: 7
        weight: 0.19609768499948813
      - from: 7
        to: 6
        weight: 0.87544149887393
      - from: 6
        to: 8
        weight: 0.19609768499948813
      - from: 8
        to: 6
        weight: -0.7253335887537408
      - from: 7
        to: 8
        weight: 0.87544149887393
      - from: 8
        to: 7
        weight: -0.7253335887537408
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13158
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
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.2814041400824697
        w_xy: -0.8598527702163834
        w_out: -1.8611162604558096
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.984008143658087
        w_xy: 0.41654094533935554
        w_out: -0.9254028786469589
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.0728365792458575
        w_xy: 0.9481416014805621
        w_out: 1.664970504514138
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9994463773463943
        w_xy: -0.2155755545313373
        w_out: 1.2783052801458643
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.13900322559071449
        w_xy: -0.9938343814381067
        w_out: -1.3940245616345979
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9699836499322699
        w_xy: 0.004925252348336152
        w_out: -1.5737787520274986
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.34459819471940767
        w_xy: 0.9948783238845366
        w_out: 1.0604509040156478
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8969435989890525
        w_xy: 0.20594632089945136
        w_out: 1.7985489024200492
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5347118028789
        w_xy: -0.9512265288357765
        w_out: -0.6792356061131273
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.2814041400824697
      - from: 1
        to: 0
        weight: -0.984008143658087
      - from: 0
        to: 2
        weight: -0.2814041400824697
      - from: 2
        to: 0
        weight: 0.0728365792458575
      - from: 1
        to: 2
        weight: -0.984008143658087
      - from: 2
        to: 1
        weight: 0.0728365792458575
      - from: 1
        to: 3
        weight: -0.984008143658087
      - from: 3
        to: 1
        weight: 0.9994463773463943
      - from: 2
        to: 3
        weight: 0.0728365792458575
      - from: 3
        to: 2
        weight: 0.9994463773463943
      - from: 2
        to: 4
        weight: 0.0728365792458575
      - from: 4
        to: 2
        weight: 0.13900322559071449
      - from: 3
        to: 4
        weight: 0.9994463773463943
      - from: 4
        to: 3
        weight: 0.13900322559071449
      - from: 3
        to: 5
        weight: 0.9994463773463943
      - from: 5
        to: 3
        weight: -0.9699836499322699
      - from: 4
        to: 5
        weight: 0.13900322559071449
      - from: 5
        to: 4
        weight: -0.9699836499322699
      - from: 4
        to: 6
        weight: 0.13900322559071449
      - from: 6
        to: 4
        weight: -0.34459819471940767
      - from: 5
        to: 6
        weight: -0.9699836499322699
      - from: 6
        to: 5
        weight: -0.34459819471940767
      - from: 5
        to: 7
        weight: -0.9699836499322699
      - from: 7
        to: 5
        weight: 0.8969435989890525
      - from: 6
        to: 7
        weight: -0.34459819471940767
      - from: 7
        to: 6
        weight: 0.8969435989890525
      - from: 6
        to: 8
        weight: -0.34459819471940767
      - from: 8
        to: 6
        weight: 0.5347118028789
      - from: 7
        to: 8
        weight: 0.8969435989890525
      - from: 8
        to: 7
        weight: 0.5347118028789
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13216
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.5928777444030066
        w_xy: -0.4361776963075006
        w_out: 1.9916078867238862
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7732196069763401
        w_xy: -0.20069923330985945
        w_out: 1.8848979040465905
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9057634102896787
        w_xy: 0.04718583935032296
        w_out: 1.6616693270349259
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9823157038560529
        w_xy: 0.29215402846907856
        w_out: 1.3357214601248586
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9981442602055933
        w_xy: 0.5190621536165929
        w_out: 0.9272033984992697
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.952270606641063
        w_xy: 0.7138834520019034
        w_out: 0.461368472961196
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8475305114122124
        w_xy: 0.8645746698309966
        w_out: -0.03298683334882744
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6903986852396149
        w_xy: 0.9618205392358904
        w_out: -0.5253029950213071
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.490588534600893
        w_xy: 0.9996096194995281
        w_out: -0.9851465403000217
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.0365079626192772
      - from: 1
        to: 0
        weight: 0.9998759735275723
      - from: 0
        to: 2
        weight: 0.6500573101737289
      - from: 2
        to: 0
        weight: -0.6179459245831742
      - from: 1
        to: 2
        weight: 0.21115740659781568
      - from: 2
        to: 1
        weight: 0.9728566961007984
      - from: 1
        to: 3
        weight: 0.44250028022433463
      - from: 3
        to: 1
        weight: -0.40488442328122826
      - from: 2
        to: 3
        weight: 0.4457696740276739
      - from: 3
        to: 2
        weight: 0.8856984082400448
      - from: 2
        to: 4
        weight: 0.2075892431779965
      - from: 4
        to: 2
        weight: -0.16679421152906107
      - from: 3
        to: 4
        weight: 0.6528258304856405
      - from: 4
        to: 3
        weight: 0.7437889673800934
      - from: 3
        to: 5
        weight: -0.04015432276133978
      - from: 5
        to: 3
        weight: 0.08160670566171385
      - from: 4
        to: 5
        weight: 0.8195263008610586
      - from: 5
        to: 4
        weight: 0.5559007789314898
      - from: 4
        to: 6
        weight: -0.285415671900207
      - from: 6
        to: 4
        weight: 0.3249629471639326
      - from: 5
        to: 6
        weight: 0.9355661745052826
      - from: 6
        to: 5
        weight: 0.33364851314404265
      - from: 5
        to: 7
        weight: -0.5130335015575033
      - from: 7
        to: 5
        weight: 0.5482309781943723
      - from: 6
        to: 7
        weight: 0.9937722231311288
      - from: 7
        to: 6
        weight: 0.09077112189497875
      - from: 6
        to: 8
        weight: -0.7089371771910841
      - from: 8
        to: 6
        weight: 0.7376090553909082
      - from: 7
        to: 8
        weight: 0.9905463277353947
      - from: 8
        to: 7
        weight: -0.15771746108317064
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13315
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
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.34988459914489745
        w_xy: 0.23489725142014084
        w_out: -1.9122733114663617
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7154583914510637
        w_xy: -0.7941545047054257
        w_out: -1.3087394402093113
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9282145579885972
        w_xy: -0.8768400219708197
        w_out: 0.8543735990060771
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.034849793530767705
        w_xy: 0.08537414811416781
        w_out: 1.9993594039338194
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9000442550063605
        w_xy: 0.9458509220527145
        w_out: 0.7617783052935834
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.762386940589221
        w_xy: 0.6791901247481444
        w_out: -1.3835874440090248
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2837803139549456
        w_xy: -0.3968378675045825
        w_out: -1.88018026844273
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9917764610019411
        w_xy: -0.9999680069057322
        w_out: -0.13622781046282662
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5179071730142157
        w_xy: -0.41147113157767
        w_out: 1.770062580314779
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.34988459914489745
      - from: 1
        to: 0
        weight: 0.7154583914510637
      - from: 0
        to: 2
        weight: -0.34988459914489745
      - from: 2
        to: 0
        weight: 0.9282145579885972
      - from: 1
        to: 2
        weight: 0.7154583914510637
      - from: 2
        to: 1
        weight: 0.9282145579885972
      - from: 1
        to: 3
        weight: 0.7154583914510637
      - from: 3
        to: 1
        weight: 0.034849793530767705
      - from: 2
        to: 3
        weight: 0.9282145579885972
      - from: 3
        to: 2
        weight: 0.034849793530767705
      - from: 2
        to: 4
        weight: 0.9282145579885972
      - from: 4
        to: 2
        weight: -0.9000442550063605
      - from: 3
        to: 4
        weight: 0.034849793530767705
      - from: 4
        to: 3
        weight: -0.9000442550063605
      - from: 3
        to: 5
        weight: 0.034849793530767705
      - from: 5
        to: 3
        weight: -0.762386940589221
      - from: 4
        to: 5
        weight: -0.9000442550063605
      - from: 5
        to: 4
        weight: -0.762386940589221
      - from: 4
        to: 6
        weight: -0.9000442550063605
      - from: 6
        to: 4
        weight: 0.2837803139549456
      - from: 5
        to: 6
        weight: -0.762386940589221
      - from: 6
        to: 5
        weight: 0.2837803139549456
      - from: 5
        to: 7
        weight: -0.762386940589221
      - from: 7
        to: 5
        weight: 0.9917764610019411
      - from: 6
        to: 7
        weight: 0.2837803139549456
      - from: 7
        to: 6
        weight: 0.9917764610019411
      - from: 6
        to: 8
        weight: 0.2837803139549456
      - from: 8
        to: 6
        weight: 0.5179071730142157
      - from: 7
        to: 8
        weight: 0.9917764610019411
      - from: 8
        to: 7
        weight: 0.5179071730142157
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13319
  body:
    core:
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.9918663635334144
        w_xy: -0.17444102229155803
        w_out: -1.1846060692122407
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.048452272856310666
        w_xy: 0.9999997088998539
        w_out: -1.3789747038769815
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9748894339634868
        w_xy: -0.17594346180246562
        w_out: 1.6677775500601766
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.39003850366012416
        w_xy: -0.9383518318607739
        w_out: 0.7946111573072364
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8382259542989695
        w_xy: 0.5047274800167639
        w_out: -1.9461970515165872
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6837399577079263
        w_xy: 0.761503102686333
        w_out: -0.11269370896001502
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5986540122235794
        w_xy: -0.7715464294585478
        w_out: 1.9856831900856042
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8934990959926196
        w_xy: -0.4911651263504882
        w_out: -0.5830590737060414
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2855857013014962
        w_xy: 0.943643118957211
        w_out: -1.781388277878492
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.9247179921972448
      - from: 1
        to: 0
        weight: 0.4525838664833073
      - from: 0
        to: 2
        weight: 0.6148233745356569
      - from: 2
        to: 0
        weight: -0.6882720736885324
      - from: 1
        to: 2
        weight: -0.5367692832711649
      - from: 2
        to: 1
        weight: -0.9572198873343406
      - from: 1
        to: 3
        weight: -0.8841798446320167
      - from: 3
        to: 1
        weight: -0.5936530106986574
      - from: 2
        to: 3
        weight: -0.7366423090518996
      - from: 3
        to: 2
        weight: -0.11718877246156366
      - from: 2
        to: 4
        weight: -0.3050203856442377
      - from: 4
        to: 2
        weight: 0.8962789381238744
      - from: 3
        to: 4
        weight: 0.7948773938254543
      - from: 4
        to: 3
        weight: 0.9982810268678011
      - from: 3
        to: 5
        weight: 0.9910542862052988
      - from: 5
        to: 3
        weight: 0.27961068594201527
      - from: 4
        to: 5
        weight: 0.45812952242325233
      - from: 5
        to: 4
        weight: -0.2325935119400406
      - from: 4
        to: 6
        weight: -0.04222976022154845
      - from: 6
        to: 4
        weight: -0.9942502125842966
      - from: 5
        to: 6
        weight: -0.9553989169158064
      - from: 6
        to: 5
        weight: -0.9167838454592314
      - from: 5
        to: 7
        weight: -0.976257629149349
      - from: 7
        to: 5
        weight: 0.0687592632652517
      - from: 6
        to: 7
        weight: -0.1233724683678879
      - from: 7
        to: 6
        weight: 0.5538204401662172
      - from: 6
        to: 8
        weight: 0.38429538552925274
      - from: 8
        to: 6
        weight: 0.9701580265851771
      - from: 7
        to: 8
        weight: 0.9986267281799176
      - from: 8
        to: 7
        weight: 0.7227336997628379
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13527
  body:
    core:
      front:
        type: hinge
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.8075314290790264
        w_xy: -0.76804484759172
        w_out: 1.2308541417017385
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9809531363584327
        w_xy: 0.9913905686500991
        w_out: 0.32534993613105617
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5218175855271248
        w_xy: -0.5754485637421418
        w_out: -1.6717555476583634
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2738065180196927
        w_xy: -0.21156536312914376
        w_out: 1.9401472701799136
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8928693834483108
        w_xy: 0.8621536025216433
        w_out: -0.9574555392024546
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9361748674981119
        w_xy: -0.9567912071000332
        w_out: -0.6426412728058268
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3757978866596106
        w_xy: 0.4344521181796875
        w_out: 1.8283376548568784
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.42690838798354525
        w_xy: 0.36803882557474793
        w_out: -1.8350498316581305
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9543273024477931
        w_xy: -0.9332038240265489
        w_out: 0.6584495269688757
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.8075314290790264
      - from: 1
        to: 0
        weight: -0.9809531363584327
      - from: 0
        to: 2
        weight: 0.8075314290790264
      - from: 2
        to: 0
        weight: 0.5218175855271248
      - from: 1
        to: 2
        weight: -0.9809531363584327
      - from: 2
        to: 1
        weight: 0.5218175855271248
      - from: 1
        to: 3
        weight: -0.9809531363584327
      - from: 3
        to: 1
        weight: 0.2738065180196927
      - from: 2
        to: 3
        weight: 0.5218175855271248
      - from: 3
        to: 2
        weight: 0.2738065180196927
      - from: 2
        to: 4
        weight: 0.5218175855271248
      - from: 4
        to: 2
        weight: -0.8928693834483108
      - from: 3
        to: 4
        weight: 0.2738065180196927
      - from: 4
        to: 3
        weight: -0.8928693834483108
      - from: 3
        to: 5
        weight: 0.2738065180196927
      - from: 5
        to: 3
        weight: 0.9361748674981119
      - from: 4
        to: 5
        weight: -0.8928693834483108
      - from: 5
        to: 4
        weight: 0.9361748674981119
      - from: 4
        to: 6
        weight: -0.8928693834483108
      - from: 6
        to: 4
        weight: -0.3757978866596106
      - from: 5
        to: 6
        weight: 0.9361748674981119
      - from: 6
        to: 5
        weight: -0.3757978866596106
      - from: 5
        to: 7
        weight: 0.9361748674981119
      - from: 7
        to: 5
        weight: -0.42690838798354525
      - from: 6
        to: 7
        weight: -0.3757978866596106
      - from: 7
        to: 6
        weight: -0.42690838798354525
      - from: 6
        to: 8
        weight: -0.3757978866596106
      - from: 8
        to: 6
        weight: 0.9543273024477931
      - from: 7
        to: 8
        weight: -0.42690838798354525
      - from: 8
        to: 7
        weight: 0.9543273024477931
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13683
  body:
    core:
      left:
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.7308079187392547
        w_xy: -0.8086351107091819
        w_out: 1.2732744498495927
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4707466840762759
        w_xy: -0.5748824480737083
        w_out: 1.7036899862034292
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.1600773361388354
        w_xy: -0.2793264482385177
        w_out: 1.950948553590961
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.16780129278564926
        w_xy: 0.046258832760375575
        w_out: 1.9884683618271264
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.47764026870745613
        w_xy: 0.3668710096940215
        w_out: 1.812215804793217
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7361300293488128
        w_xy: 0.6480423360730998
        w_out: 1.4411390974698393
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9154813633794331
        w_xy: 0.8595451951851404
        w_out: 0.9151312283218764
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9964129185655618
        w_xy: 0.97864175155751
        w_out: 0.29074122196398605
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.970224063652886
        w_xy: 0.9925284056761335
        w_out: -0.36490522271291986
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.5317414144371356
      - from: 1
        to: 0
        weight: 0.9554838785694537
      - from: 0
        to: 2
        weight: -0.932320334361845
      - from: 2
        to: 0
        weight: 0.21872058732700586
      - from: 1
        to: 2
        weight: -0.7770864491441977
      - from: 2
        to: 1
        weight: 0.9995540125270371
      - from: 1
        to: 3
        weight: -0.7652367562486428
      - from: 3
        to: 1
        weight: 0.5225772741137137
      - from: 2
        to: 3
        weight: -0.9388899946116529
      - from: 3
        to: 2
        weight: 0.9361660498032334
      - from: 2
        to: 4
        weight: -0.5158856024901537
      - from: 4
        to: 2
        weight: 0.7702537459831329
      - from: 3
        to: 4
        weight: -0.9997571919180955
      - from: 4
        to: 3
        weight: 0.7721345794462021
      - from: 3
        to: 5
        weight: -0.21107362895188025
      - from: 5
        to: 3
        weight: 0.9351232854929901
      - from: 4
        to: 5
        weight: -0.9531444495307931
      - from: 5
        to: 4
        weight: 0.5250939757663942
      - from: 4
        to: 6
        weight: 0.11643003522295894
      - from: 6
        to: 4
        weight: 0.9994614208344258
      - from: 5
        to: 6
        weight: -0.8040629189385736
      - from: 6
        to: 5
        weight: 0.22160259653313222
      - from: 5
        to: 7
        weight: 0.4314167670211543
      - from: 7
        to: 5
        weight: 0.9563514136609647
      - from: 6
        to: 7
        weight: -0.5685397655842407
      - from: 7
        to: 6
        weight: -0.10571240097854627
      - from: 6
        to: 8
        weight: 0.7000235893001755
      - from: 8
        to: 6
        weight: 0.8104278502588129
      - from: 7
        to: 8
        weight: -0.27189515172682804
      - from: 8
        to: 7
        weight: -0.42166267656183803
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13820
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
      left:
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
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.1773317620044015
        w_xy: 0.642077261201403
        w_out: -1.9330547072799582
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.20921603884859782
        w_xy: 0.6168278762751254
        w_out: -1.9487069745738284
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.24087936960348394
        w_xy: 0.5909270799762276
        w_out: -1.9623012773463684
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2722883156802049
        w_xy: 0.5644022252728845
        w_out: -1.9738232591072682
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.30340970713709176
        w_xy: 0.5372813241805632
        w_out: -1.9832607518754053
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9476439120997184
        w_xy: 0.3618910510987717
        w_out: 1.3818401960362519
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7144366525618061
        w_xy: -0.9949539570143862
        w_out: 0.6617638816375965
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.29951127327393845
        w_xy: 0.5407252009615862
        w_out: -1.9821884135407581
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.986151480194216
        w_xy: 0.5044113034114986
        w_out: 1.1364655380196158
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.6871786071146123
      - from: 1
        to: 0
        weight: -0.3602636582218681
      - from: 0
        to: 2
        weight: 0.9727758263739935
      - from: 2
        to: 0
        weight: -0.7927915732592848
      - from: 0
        to: 5
        weight: -0.4704370646923493
      - from: 5
        to: 0
        weight: -0.9417367639910559
      - from: 1
        to: 2
        weight: 0.7104214649390811
      - from: 2
        to: 1
        weight: -0.3297624180469008
      - from: 1
        to: 3
        weight: 0.9797923343952715
      - from: 3
        to: 1
        weight: -0.7725687693788297
      - from: 2
        to: 3
        weight: 0.7329140703196924
      - from: 3
        to: 2
        weight: -0.2989129267671433
      - from: 2
        to: 4
        weight: 0.9857741163706301
      - from: 4
        to: 2
        weight: -0.7515300813565232
      - from: 3
        to: 4
        weight: 0.7546326695651684
      - from: 4
        to: 3
        weight: -0.26774776350268986
      - from: 5
        to: 6
        weight: -0.9156162869731128
      - from: 6
        to: 5
        weight: 0.6496179211162698
      - from: 5
        to: 7
        weight: -0.8763836143926934
      - from: 7
        to: 5
        weight: 0.46324575265761503
      - from: 6
        to: 7
        weight: 0.7736334329152877
      - from: 7
        to: 6
        weight: 0.38288498709726543
      - from: 6
        to: 8
        weight: 0.8267424386460195
      - from: 8
        to: 6
        weight: -0.9999410652313777
      - from: 7
        to: 8
        weight: 0.21378068466846353
      - from: 8
        to: 7
        weight: -0.9969688810149245
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13849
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.9659577461579731
        w_xy: 0.2708422962417948
        w_out: -0.9892897786365874
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8890710287604457
        w_xy: -0.46892777309150363
        w_out: 0.5979487701596964
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7716958511148163
        w_xy: 0.6456581918121506
        w_out: -0.17937706331580383
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6191775006733684
        w_xy: -0.7929852162173893
        w_out: -0.24736350840225135
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.4384616915232667
        w_xy: 0.9041995461746799
        w_out: 0.66283909987375
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.23777825527332888
        w_xy: -0.9742364603829903
        w_out: -1.0481288752766051
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.026266352989676306
        w_xy: 0.9999064647241964
        w_out: 1.3856866664748944
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.1864417239015034
        w_xy: -0.9800405424193076
        w_out: -1.6601400287839554
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.39065920995957376
        w_xy: 0.9155433912703141
        w_out: 1.8589903049645506
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.8367150653909523
      - from: 1
        to: 0
        weight: 0.2513710538296919
      - from: 0
        to: 2
        weight: -0.14947946740740412
      - from: 2
        to: 0
        weight: 0.7180017901724366
      - from: 1
        to: 2
        weight: 0.9338626679019525
      - from: 2
        to: 1
        weight: -0.04027714797940646
      - from: 1
        to: 3
        weight: 0.35587508876950374
      - from: 3
        to: 1
        weight: -0.8493410814198453
      - from: 2
        to: 3
        weight: -0.9884819905754585
      - from: 3
        to: 2
        weight: -0.1726509866918814
      - from: 2
        to: 4
        weight: -0.5460640923037536
      - from: 4
        to: 2
        weight: 0.9420012216211441
      - from: 3
        to: 4
        weight: 0.998085659283524
      - from: 4
        to: 3
        weight: 0.3777165632712521
      - from: 3
        to: 5
        weight: 0.711385235364605
      - from: 5
        to: 3
        weight: -0.9917624507326898
      - from: 4
        to: 5
        weight: -0.9622363211644056
      - from: 5
        to: 4
        weight: -0.5655808572057713
      - from: 4
        to: 6
        weight: -0.8443097623043542
      - from: 6
        to: 4
        weight: 0.9963586331122163
      - from: 5
        to: 6
        weight: 0.8825665617533428
      - from: 6
        to: 5
        weight: 0.7276884935580631
      - from: 5
        to: 7
        weight: 0.9387842654076463
      - from: 7
        to: 5
        weight: -0.9555804577580761
      - from: 6
        to: 7
        weight: -0.762704556733208
      - from: 7
        to: 6
        weight: -0.8566570603744766
      - from: 6
        to: 8
        weight: -0.9905063582063369
      - from: 8
        to: 6
        weight: 0.8712849703712401
      - from: 7
        to: 8
        weight: 0.6081088441381105
      - from: 8
        to: 7
        weight: 0.9466133051005106
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 13877
  body:
    core:
      left:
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8438475559650447
        w_xy: 0.7098627465447658
        w_out: 1.2481353571409963
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7395704023828709
        w_xy: 0.5788530396765824
        w_out: 1.4971624303390025
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6134722662701425
        w_xy: 0.43076430689572814
        w_out: 1.702015811441475
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.4692736659390919
        w_xy: 0.26996589781458785
        w_out: 1.8566513131256661
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3112291728661019
        w_xy: 0.10120216031971249
        w_out: 1.9565064237361842
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.14400188080300919
        w_xy: -0.0705475411419147
        w_out: 1.9986349239311
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.027474178538010496
        w_xy: -0.24021574142681434
        w_out: 1.9817938147155512
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.19813961380864234
        w_xy: -0.40279638996498485
        w_out: 1.9064799920561744
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3629589510775169
        w_xy: -0.5534925539963695
        w_out: 1.7749155859939558
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.031303628542265066
      - from: 1
        to: 0
        weight: -0.9725747111212579
      - from: 0
        to: 2
        weight: 0.8086162292266361
      - from: 2
        to: 0
        weight: -0.509783061297934
      - from: 1
        to: 2
        weight: 0.14020965614919842
      - from: 2
        to: 1
        weight: -0.9980313200631802
      - from: 1
        to: 3
        weight: 0.897372307072701
      - from: 3
        to: 1
        weight: -0.6494907528957938
      - from: 2
        to: 3
        weight: 0.30758606293479956
      - from: 3
        to: 2
        weight: -0.9940410718433266
      - from: 2
        to: 4
        weight: 0.9596514661927781
      - from: 4
        to: 2
        weight: -0.7700352568822614
      - from: 3
        to: 4
        weight: 0.46588716048098744
      - from: 4
        to: 3
        weight: -0.9607216985077839
      - from: 3
        to: 5
        weight: 0.9936161635499935
      - from: 5
        to: 3
        weight: -0.8678599145441576
      - from: 4
        to: 5
        weight: 0.6104422839355804
      - from: 5
        to: 4
        weight: -0.8990562862659807
      - from: 4
        to: 6
        weight: 0.998264272686474
      - from: 6
        to: 4
        weight: -0.9400784149379683
      - from: 5
        to: 6
        weight: 0.7369863426277752
      - from: 6
        to: 5
        weight: -0.8108642695881617
      - from: 5
        to: 7
        weight: 0.973458651407318
      - from: 7
        to: 5
        weight: -0.9845599553295677
      - from: 6
        to: 7
        weight: 0.84178566132507
      - from: 7
        to: 6
        weight: -0.6987477488951391
      - from: 6
        to: 8
        weight: 0.9199311881532317
      - from: 8
        to: 6
        weight: -0.9999921104073282
      - from: 7
        to: 8
        weight: 0.9217481421079992
      - from: 8
        to: 7
        weight: -0.566014715733825
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 14011
  body:
    core:
      front:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.038012622467635745
        w_xy: -0.08867710316465503
        w_out: -1.9959808028639163
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5886138931654499
        w_xy: -0.6288825362460355
        w_out: -1.586425784700818
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9393275202951853
        w_xy: -0.955525480043795
        w_out: -0.6381357562338535
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9710545133162433
        w_xy: -0.9576811176584415
        w_out: 0.5268590664474463
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6730206891077064
        w_xy: -0.6346174151910436
        w_out: 1.5129375935613667
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.14643548141952398
        w_xy: -0.09604371344786122
        w_out: 1.9852369966111212
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.42987781399403086
        w_xy: 0.47514551399651833
        w_out: 1.7833689194426923
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8602087188130282
        w_xy: 0.8849798732539695
        w_out: 0.9758858286650735
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.99842097713599
        w_xy: 0.9942835390909864
        w_out: -0.1629987477864736
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9708053286421874
      - from: 1
        to: 0
        weight: 0.6140649776263438
      - from: 0
        to: 2
        weight: 0.49903346134084453
      - from: 2
        to: 0
        weight: -0.9779530738818599
      - from: 1
        to: 2
        weight: -0.9396841073048939
      - from: 2
        to: 1
        weight: 0.06982248707183675
      - from: 1
        to: 3
        weight: -0.06878395923730318
      - from: 3
        to: 1
        weight: -0.6954901724003514
      - from: 2
        to: 3
        weight: -0.5894551583238822
      - from: 3
        to: 2
        weight: -0.49813105171123917
      - from: 2
        to: 4
        weight: -0.6132430056981035
      - from: 4
        to: 2
        weight: -0.17684546600383735
      - from: 3
        to: 4
        weight: -0.03905288018006237
      - from: 4
        to: 3
        weight: -0.8969240537302596
      - from: 3
        to: 5
        weight: -0.9494505977387725
      - from: 5
        to: 3
        weight: 0.4018542677810124
      - from: 4
        to: 5
        weight: 0.5246113822362648
      - from: 5
        to: 4
        weight: -0.9911302329756675
      - from: 4
        to: 6
        weight: -0.9632338554748456
      - from: 6
        to: 4
        weight: 0.8440881390077297
      - from: 5
        to: 6
        weight: 0.9101226411271987
      - from: 6
        to: 5
        weight: -0.7487580727714832
      - from: 5
        to: 7
        weight: -0.6499121165204249
      - from: 7
        to: 5
        weight: 0.9996777583248267
      - from: 6
        to: 7
        weight: 0.9865649633089939
      - from: 7
        to: 6
        weight: -0.2521148385972536
      - from: 6
        to: 8
        weight: -0.11588644412844577
      - from: 8
        to: 6
        weight: 0.8157863804055876
      - from: 7
        to: 8
        weight: 0.7279792679186092
      - from: 8
        to: 7
        weight: 0.33014418137628865
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 14142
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.8650232918302488
        w_xy: -0.8548738415067734
        w_out: 1.0206180953171948
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8006016955191672
        w_xy: -0.7885266137675415
        w_out: 1.2142575750765618
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.725252201356581
        w_xy: -0.711416308287316
        w_out: 1.391322917134101
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.640003300263731
        w_xy: -0.624595450368381
        w_out: 1.5493972493024621
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5460186061678795
        w_xy: -0.5292491105296093
        w_out: 1.6863229192002545
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.44458097313045636
        w_xy: -0.4266787287605784
        w_out: 1.8002309453573342
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.33707498489433313
        w_xy: -0.31828435037824826
        w_out: 1.889566528075827
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.22496805586100962
        w_xy: -0.2055455159597499
        w_out: 1.9531102718336937
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.10979040146192602
        w_xy: -0.09000106619617373
        w_out: 1.9899948295533885
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.640080463154736
      - from: 1
        to: 0
        weight: -0.4559987937009267
      - from: 0
        to: 2
        weight: -0.6497001147646972
      - from: 2
        to: 0
        weight: -0.912521770659784
      - from: 1
        to: 2
        weight: 0.7253213407344872
      - from: 2
        to: 1
        weight: -0.556686903323418
      - from: 1
        to: 3
        weight: -0.5566034726853606
      - from: 3
        to: 1
        weight: -0.8585882109605409
      - from: 2
        to: 3
        weight: 0.8006618676586951
      - from: 3
        to: 2
        weight: -0.6497764559495455
      - from: 2
        to: 4
        weight: -0.4559094124050121
      - from: 4
        to: 2
        weight: -0.7929352603102231
      - from: 3
        to: 4
        weight: 0.8650736754053916
      - from: 4
        to: 3
        weight: -0.7339968158464159
      - from: 3
        to: 5
        weight: -0.34899236819122215
      - from: 5
        to: 3
        weight: -0.7164590556298137
      - from: 4
        to: 5
        weight: 0.9176775681654413
      - from: 5
        to: 4
        weight: -0.8081984082690339
      - from: 4
        to: 6
        weight: -0.23731171559152367
      - from: 6
        to: 4
        weight: -0.6302034669954019
      - from: 5
        to: 6
        weight: 0.9577555235190937
      - from: 6
        to: 5
        weight: -0.8713684107028434
      - from: 5
        to: 7
        weight: -0.1223918515319148
      - from: 7
        to: 5
        weight: -0.5353458492227386
      - from: 6
        to: 7
        weight: 0.9847604931592403
      - from: 7
        to: 6
        weight: -0.9226445774921833
      - from: 6
        to: 8
        weight: -0.005801386899158379
      - from: 8
        to: 6
        weight: -0.433180971437668
      - from: 7
        to: 8
        weight: 0.9983238698853691
      - from: 8
        to: 7
        weight: -0.9613270091539202
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 14274
  body:
    core:
      front:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: brick
                      front:
                        type: brick
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.16297719534411656
        w_xy: -0.3065711663379344
        w_out: -1.9437887081200895
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7065543071879355
        w_xy: -0.8031110338270113
        w_out: -1.3070595766319026
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9863740586508695
        w_xy: -0.9998488277599319
        w_out: -0.18240392585736565
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8979794840369072
        w_xy: -0.8233421521495706
        w_out: 1.0103432750185746
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4743683578058238
        w_xy: -0.33948110825917116
        w_out: 1.8259284197206842
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.1263249044057845
        w_xy: 0.2711085396503384
        w_out: 1.9598928378480311
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6798609658226702
        w_xy: 0.7804931250934043
        w_out: 1.3622274912406764
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.5376159395723118
      - from: 1
        to: 0
        weight: 0.9984953149848016
      - from: 0
        to: 2
        weight: -0.9632691787814351
      - from: 2
        to: 0
        weight: 0.27004200679225215
      - from: 1
        to: 2
        weight: 0.053277347030101056
      - from: 2
        to: 1
        weight: 0.8440285764400088
      - from: 1
        to: 3
        weight: -0.6272459560238739
      - from: 3
        to: 1
        weight: -0.34052296456124437
      - from: 2
        to: 3
        weight: 0.6242821519152578
      - from: 3
        to: 2
        weight: 0.37448520876267444
      - from: 2
        to: 4
        weight: -0.05707125193306473
      - from: 4
        to: 2
        weight: -0.8239704059980242
      - from: 3
        to: 4
        weight: 0.962241866215085
      - from: 4
        to: 3
        weight: -0.23485382523511875
      - from: 3
        to: 5
        weight: 0.5344082019984298
      - from: 5
        to: 3
        weight: -0.9998289514262793
      - from: 4
        to: 5
        weight: 0.9409958236482142
      - from: 5
        to: 4
        weight: -0.7565217143694611
      - from: 4
        to: 6
        weight: 0.9263925919397352
      - from: 6
        to: 4
        weight: -0.8024504471645387
      - from: 5
        to: 6
        weight: 0.5684751910746718
      - from: 6
        to: 5
        weight: -0.9957793649376178
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 14299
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.8013472494305364
        w_xy: -0.9334304398743142
        w_out: -0.9660302101759649
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.994916822940437
        w_xy: 0.9304394874147703
        w_out: -0.47157442048584436
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6652299887624593
        w_xy: -0.4381026795733529
        w_out: 1.6611640095568971
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.014321121684701376
        w_xy: -0.284645383788377
        w_out: -1.9770979400049458
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.68634032743992
        w_xy: 0.8576899568162607
        w_out: 1.2532171423467968
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9973927006853275
        w_xy: -0.97964982068498
        w_out: 0.1297678988391677
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7838865283507285
        w_xy: 0.586382648339049
        w_out: -1.4445041346836884
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.15811106937619418
        w_xy: 0.1152806341395626
        w_out: 1.9995325969969522
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5508197130081524
        w_xy: -0.7563143955316064
        w_out: -1.5029472764944483
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.8013472494305364
      - from: 1
        to: 0
        weight: -0.994916822940437
      - from: 0
        to: 2
        weight: 0.8013472494305364
      - from: 2
        to: 0
        weight: 0.6652299887624593
      - from: 1
        to: 2
        weight: -0.994916822940437
      - from: 2
        to: 1
        weight: 0.6652299887624593
      - from: 1
        to: 3
        weight: -0.994916822940437
      - from: 3
        to: 1
        weight: 0.014321121684701376
      - from: 2
        to: 3
        weight: 0.6652299887624593
      - from: 3
        to: 2
        weight: 0.014321121684701376
      - from: 2
        to: 4
        weight: 0.6652299887624593
      - from: 4
        to: 2
        weight: -0.68634032743992
      - from: 3
        to: 4
        weight: 0.014321121684701376
      - from: 4
        to: 3
        weight: -0.68634032743992
      - from: 3
        to: 5
        weight: 0.014321121684701376
      - from: 5
        to: 3
        weight: 0.9973927006853275
      - from: 4
        to: 5
        weight: -0.68634032743992
      - from: 5
        to: 4
        weight: 0.9973927006853275
      - from: 4
        to: 6
        weight: -0.68634032743992
      - from: 6
        to: 4
        weight: -0.7838865283507285
      - from: 5
        to: 6
        weight: 0.9973927006853275
      - from: 6
        to: 5
        weight: -0.7838865283507285
      - from: 5
        to: 7
        weight: 0.9973927006853275
      - from: 7
        to: 5
        weight: 0.15811106937619418
      - from: 6
        to: 7
        weight: -0.7838865283507285
      - from: 7
        to: 6
        weight: 0.15811106937619418
      - from: 6
        to: 8
        weight: -0.7838865283507285
      - from: 8
        to: 6
        weight: 0.5508197130081524
      - from: 7
        to: 8
        weight: 0.15811106937619418
      - from: 8
        to: 7
        weight: 0.5508197130081524
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 14511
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
  brain:
    weights:
      oscillators:
      - w_yx: -0.37108009553762944
        w_xy: 0.785572346084465
        w_out: -1.6019237976781346
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.501515537324499
        w_xy: -0.866824677443548
        w_out: 1.4118416069154371
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6213992981645933
        w_xy: 0.9298393735700868
        w_out: -1.1920548485474498
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7282090729627678
        w_xy: -0.9732906311359674
        w_out: 0.9471877457099127
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8196976279210909
        w_xy: 0.996264253526232
        w_out: -0.6823922016863854
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8939400814150495
        w_xy: -0.998276885160418
        w_out: 0.40323940597894176
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.949374402712445
        w_xy: 0.9792861810954745
        w_out: -0.11560261876894806
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9671969592707438
        w_xy: 0.7107089257426882
        w_out: 0.99127133061281
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.977370253392084
        w_xy: -0.7407604244368338
        w_out: -0.914446326241123
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.02927415108394548
      - from: 1
        to: 0
        weight: 0.7683398045166735
      - from: 0
        to: 2
        weight: 0.31609937923402726
      - from: 2
        to: 0
        weight: -0.9803670691000593
      - from: 0
        to: 7
        weight: -0.4822039796242529
      - from: 7
        to: 0
        weight: 0.41742831633742944
      - from: 0
        to: 8
        weight: 0.9231875674612533
      - from: 8
        to: 0
        weight: -0.1975074057286022
      - from: 1
        to: 2
        weight: 0.1735725126131385
      - from: 2
        to: 1
        weight: -0.8528508500609532
      - from: 1
        to: 3
        weight: -0.17552346852902767
      - from: 3
        to: 1
        weight: 0.998579676275361
      - from: 2
        to: 3
        weight: -0.31421897975837426
      - from: 3
        to: 2
        weight: 0.9194182639621518
      - from: 2
        to: 4
        weight: 0.031254616128798846
      - from: 4
        to: 2
        weight: -0.9957825771508232
      - from: 3
        to: 4
        weight: 0.4482544086105174
      - from: 4
        to: 3
        weight: -0.9666414951691835
      - from: 3
        to: 5
        weight: 0.11367182055937013
      - from: 5
        to: 3
        weight: 0.9720346215433346
      - from: 4
        to: 5
        weight: -0.5728587487911544
      - from: 5
        to: 4
        weight: 0.9935269862907238
      - from: 4
        to: 6
        weight: -0.2562066488248428
      - from: 6
        to: 4
        weight: -0.9278354566862498
      - from: 5
        to: 6
        weight: 0.6854103761544389
      - from: 6
        to: 5
        weight: -0.9995090776347012
      - from: 7
        to: 8
        weight: 0.9145986852609495
      - from: 8
        to: 7
        weight: -0.6323059228009825
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 14515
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
                    attachment:
                      type: hinge
                      rotation: 1
      left:
        type: hinge
        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8499255395705526
        w_xy: -0.395786441460758
        w_out: 1.908017974527688
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5873624531865287
        w_xy: -0.713843998586241
        w_out: 1.9930171149983005
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.23745792172512203
        w_xy: -0.9257521652321478
        w_out: 1.7816524107193292
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.14775686478583153
        w_xy: -0.9999999631291959
        w_out: 1.305354026506257
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5110000424197034
        w_xy: -0.9255466627807013
        w_out: 0.6349480577955591
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7982569497405712
        w_xy: -0.7134635521246977
        w_out: -0.1298753879194591
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9668121675762518
        w_xy: -0.39528762379785964
        w_out: -0.8753862201037147
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9916013489954214
        w_xy: -0.01833198952215089
        w_out: -1.4907261551700322
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9721932988670388
        w_xy: -0.37500590975370873
        w_out: -0.9146931954898285
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.6630888857071393
      - from: 1
        to: 0
        weight: 0.6982964791825715
      - from: 0
        to: 2
        weight: 0.6255787062387831
      - from: 2
        to: 0
        weight: 0.5477888293624518
      - from: 0
        to: 8
        weight: 0.9911968218445364
      - from: 8
        to: 0
        weight: -0.8998529724177434
      - from: 1
        to: 2
        weight: -0.8970223351435719
      - from: 2
        to: 1
        weight: 0.917227012700529
      - from: 1
        to: 3
        weight: 0.283867515094306
      - from: 3
        to: 1
        weight: 0.19049957274389936
      - from: 2
        to: 3
        weight: -0.9975675732752435
      - from: 3
        to: 2
        weight: 0.9997648770605322
      - from: 2
        to: 4
        weight: -0.10005508885729733
      - from: 4
        to: 2
        weight: -0.1951171806014355
      - from: 3
        to: 4
        weight: -0.9497734122173523
      - from: 4
        to: 3
        weight: 0.9336366007328738
      - from: 3
        to: 5
        weight: -0.46909939066218986
      - from: 5
        to: 3
        weight: -0.5517197938349879
      - from: 4
        to: 5
        weight: -0.7607468964709738
      - from: 5
        to: 4
        weight: 0.7286755313951246
      - from: 4
        to: 6
        weight: -0.7683880953173549
      - from: 6
        to: 4
        weight: -0.8262810647765427
      - from: 5
        to: 6
        weight: -0.4585964775615041
      - from: 6
        to: 5
        weight: 0.4153596062791372
      - from: 5
        to: 7
        weight: -0.9534166421071646
      - from: 7
        to: 5
        weight: -0.9779734293960544
      - from: 6
        to: 7
        weight: -0.0882522562727424
      - from: 7
        to: 6
        weight: 0.04027924926529901
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 14718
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.012600286469416142
        w_xy: 0.38552526070391496
        w_out: 1.9634061018121742
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9999996274103905
        w_xy: 0.9181087705944342
        w_out: -0.40385503793122685
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.010873930278461185
        w_xy: -0.40707715301298686
        w_out: -1.9539259175848362
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9997443703190264
        w_xy: -0.9085529497110988
        w_out: 0.44972193551943784
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.0343421550638173
        w_xy: 0.428404729827864
        w_out: 1.943369043460796
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9989382148271041
        w_xy: 0.8984964804803676
        w_out: -0.49534101866394714
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.05779145597337358
        w_xy: -0.44949623881634176
        w_out: -1.9317412966921865
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9975816051579508
        w_xy: -0.8879449044116289
        w_out: 0.5406871494588249
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.08120891152164865
        w_xy: 0.4703400577288635
        w_out: 1.9190490846240111
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.012600286469416142
      - from: 1
        to: 0
        weight: -0.9999996274103905
      - from: 0
        to: 2
        weight: 0.012600286469416142
      - from: 2
        to: 0
        weight: 0.010873930278461185
      - from: 1
        to: 2
        weight: -0.9999996274103905
      - from: 2
        to: 1
        weight: 0.010873930278461185
      - from: 1
        to: 3
        weight: -0.9999996274103905
      - from: 3
        to: 1
        weight: 0.9997443703190264
      - from: 2
        to: 3
        weight: 0.010873930278461185
      - from: 3
        to: 2
        weight: 0.9997443703190264
      - from: 2
        to: 4
        weight: 0.010873930278461185
      - from: 4
        to: 2
        weight: -0.0343421550638173
      - from: 3
        to: 4
        weight: 0.9997443703190264
      - from: 4
        to: 3
        weight: -0.0343421550638173
      - from: 3
        to: 5
        weight: 0.9997443703190264
      - from: 5
        to: 3
        weight: -0.9989382148271041
      - from: 4
        to: 5
        weight: -0.0343421550638173
      - from: 5
        to: 4
        weight: -0.9989382148271041
      - from: 4
        to: 6
        weight: -0.0343421550638173
      - from: 6
        to: 4
        weight: 0.05779145597337358
      - from: 5
        to: 6
        weight: -0.9989382148271041
      - from: 6
        to: 5
        weight: 0.05779145597337358
      - from: 5
        to: 7
        weight: -0.9989382148271041
      - from: 7
        to: 5
        weight: 0.9975816051579508
      - from: 6
        to: 7
        weight: 0.05779145597337358
      - from: 7
        to: 6
        weight: 0.9975816051579508
      - from: 6
        to: 8
        weight: 0.05779145597337358
      - from: 8
        to: 6
        weight: -0.08120891152164865
      - from: 7
        to: 8
        weight: 0.9975816051579508
      - from: 8
        to: 7
        weight: -0.08120891152164865
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 14795
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.7045693546428416
        w_xy: -0.11012976481695484
        w_out: -0.8628736626603705
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9963761062695028
        w_xy: -0.8329919559522692
        w_out: -1.937541704046362
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5740936426438493
        w_xy: -0.9588601320820137
        w_out: -1.6235999360890683
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.25963393310094635
        w_xy: -0.3975262818416339
        w_out: -0.14604615761658418
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9072853972506106
        w_xy: 0.4487092524679163
        w_out: 1.4361769173462704
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9046977466163109
        w_xy: 0.9733609632041207
        w_out: 1.9891115123685055
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.25372551524314163
        w_xy: 0.8004180989619657
        w_out: 1.1164769172235343
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5790883449380729
        w_xy: 0.05382646036140433
        w_out: -0.5563215122916604
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.99687745774067
        w_xy: -0.7313418709131663
        w_out: -1.8304118739992958
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.18867478599264761
      - from: 1
        to: 0
        weight: 0.4916713017040374
      - from: 0
        to: 2
        weight: 0.9173776643776368
      - from: 2
        to: 0
        weight: 0.9715667068294311
      - from: 1
        to: 2
        weight: 0.6321519686910431
      - from: 2
        to: 1
        weight: -0.35239763624133985
      - from: 1
        to: 3
        weight: 0.2833651374487601
      - from: 3
        to: 1
        weight: 0.8050099731086784
      - from: 2
        to: 3
        weight: 0.9999239979529132
      - from: 3
        to: 2
        weight: -0.9439079771499831
      - from: 2
        to: 4
        weight: -0.5537313327395095
      - from: 4
        to: 2
        weight: 0.06151353122919096
      - from: 3
        to: 4
        weight: 0.6510640862065351
      - from: 4
        to: 3
        weight: -0.858932297938111
      - from: 3
        to: 5
        weight: -0.9939760816063687
      - from: 5
        to: 3
        weight: -0.7260688225528958
      - from: 4
        to: 5
        weight: -0.16440460858149156
      - from: 5
        to: 4
        weight: -0.15837151313199413
      - from: 4
        to: 6
        weight: -0.7218516802821892
      - from: 6
        to: 4
        weight: -0.9932875180200661
      - from: 5
        to: 6
        weight: -0.8620467545521527
      - from: 6
        to: 5
        weight: 0.6556919829687236
      - from: 5
        to: 7
        weight: 0.06761401079974526
      - from: 7
        to: 5
        weight: -0.5486305474613641
      - from: 6
        to: 7
        weight: -0.9418717061967495
      - from: 7
        to: 6
        weight: 0.9998299453084758
      - from: 6
        to: 8
        weight: 0.8086216591724619
      - from: 8
        to: 6
        weight: 0.2892224809262946
      - from: 7
        to: 8
        weight: -0.34667000544139853
      - from: 8
        to: 7
        weight: 0.6274033728921331
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 15016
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.6664904394075286
        w_xy: 0.9885019991732914
        w_out: 0.9527857401301735
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.11710629947364493
        w_xy: -0.54143201464009
        w_out: -1.9485198465339162
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8216173500575584
        w_xy: -0.27128459809708955
        w_out: 1.6283552018317344
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9712635134549712
        w_xy: 0.900793908909556
        w_out: -0.20850939131602625
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4649838741854832
        w_xy: -0.9219678302485997
        w_out: -1.352149584697937
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.35531448057899206
        w_xy: 0.32050692518745105
        w_out: 1.9996580208405916
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9356574240216637
        w_xy: 0.4974027182969642
        w_out: -1.2967324355162364
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8841205136751928
        w_xy: -0.9794001477138834
        w_out: -0.2819186885803784
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.23550829930150113
        w_xy: 0.7999768410258081
        w_out: 1.6701809639946241
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.6664904394075286
      - from: 1
        to: 0
        weight: -0.11710629947364493
      - from: 0
        to: 2
        weight: -0.6664904394075286
      - from: 2
        to: 0
        weight: 0.8216173500575584
      - from: 1
        to: 2
        weight: -0.11710629947364493
      - from: 2
        to: 1
        weight: 0.8216173500575584
      - from: 1
        to: 3
        weight: -0.11710629947364493
      - from: 3
        to: 1
        weight: -0.9712635134549712
      - from: 2
        to: 3
        weight: 0.8216173500575584
      - from: 3
        to: 2
        weight: -0.9712635134549712
      - from: 2
        to: 4
        weight: 0.8216173500575584
      - from: 4
        to: 2
        weight: 0.4649838741854832
      - from: 3
        to: 4
        weight: -0.9712635134549712
      - from: 4
        to: 3
        weight: 0.4649838741854832
      - from: 3
        to: 5
        weight: -0.9712635134549712
      - from: 5
        to: 3
        weight: 0.35531448057899206
      - from: 4
        to: 5
        weight: 0.4649838741854832
      - from: 5
        to: 4
        weight: 0.35531448057899206
      - from: 4
        to: 6
        weight: 0.4649838741854832
      - from: 6
        to: 4
        weight: -0.9356574240216637
      - from: 5
        to: 6
        weight: 0.35531448057899206
      - from: 6
        to: 5
        weight: -0.9356574240216637
      - from: 5
        to: 7
        weight: 0.35531448057899206
      - from: 7
        to: 5
        weight: 0.8841205136751928
      - from: 6
        to: 7
        weight: -0.9356574240216637
      - from: 7
        to: 6
        weight: 0.8841205136751928
      - from: 6
        to: 8
        weight: -0.9356574240216637
      - from: 8
        to: 6
        weight: -0.23550829930150113
      - from: 7
        to: 8
        weight: 0.8841205136751928
      - from: 8
        to: 7
        weight: -0.23550829930150113
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 15020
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
      left:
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
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.99565026709448
        w_xy: 0.9985030475020642
        w_out: -0.03857895994460782
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6526290344753419
        w_xy: -0.5337432839930799
        w_out: -1.6077257799607276
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.23964757307951207
        w_xy: -0.38021710051603524
        w_out: 1.900961656210548
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9302357624811057
        w_xy: 0.9741851539012493
        w_out: -0.594340106472995
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8379335723412467
        w_xy: -0.7482748327470958
        w_out: -1.21248060814326
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5352329100853678
        w_xy: -0.6539634302994112
        w_out: 1.6056265569417079
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.568866784392694
        w_xy: -0.6839442028950621
        w_out: 1.556224624625566
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6015748814425625
        w_xy: -0.7128119205439633
        w_out: 1.504290082910347
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6333039718793217
        w_xy: -0.7405196037472067
        w_out: 1.44990745038444
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9910508648704593
      - from: 1
        to: 0
        weight: 0.8065178130622378
      - from: 0
        to: 2
        weight: -0.9355181010555812
      - from: 2
        to: 0
        weight: -0.21078260929152023
      - from: 0
        to: 5
        weight: 0.2783924821432488
      - from: 5
        to: 0
        weight: -0.982125155041562
      - from: 1
        to: 2
        weight: 0.46519950457497083
      - from: 2
        to: 1
        weight: 0.014813129605030935
      - from: 1
        to: 3
        weight: 0.25386184299509995
      - from: 3
        to: 1
        weight: -0.6747873132737026
      - from: 2
        to: 3
        weight: 0.45216574003711985
      - from: 3
        to: 2
        weight: -0.823677279308173
      - from: 2
        to: 4
        weight: 0.641445623317615
      - from: 4
        to: 2
        weight: 0.9924533590952743
      - from: 3
        to: 4
        weight: -0.988986372077952
      - from: 4
        to: 3
        weight: 0.9393311227365717
      - from: 5
        to: 6
        weight: 0.3925467064531331
      - from: 6
        to: 5
        weight: -0.9999968415037064
      - from: 5
        to: 7
        weight: -0.9802222275220908
      - from: 7
        to: 5
        weight: 0.5309800668753005
      - from: 6
        to: 7
        weight: 0.3551318154114502
      - from: 7
        to: 6
        weight: -0.9990817698732595
      - from: 6
        to: 8
        weight: -0.9714427366096654
      - from: 8
        to: 6
        weight: 0.49637052823911193
      - from: 7
        to: 8
        weight: 0.31713898069802016
      - from: 8
        to: 7
        weight: -0.9965407865069439
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 15059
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
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    attachment:
                      type: hinge
                      attachment:
                        type: hinge
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: -0.8667304774185682
        w_xy: 0.9630049822436773
        w_out: -0.7742691897790724
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5910603782503661
        w_xy: -0.373744331246574
        w_out: -1.7477225143383346
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7367408556689325
        w_xy: -0.8808088377590374
        w_out: 1.1586390391583679
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7530889436558134
        w_xy: 0.5674572104501506
        w_out: 1.4929075140664656
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5711169185350765
        w_xy: 0.7560101693660206
        w_out: -1.4869684115909183
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8786924774858981
        w_xy: -0.7337236014501238
        w_out: -1.1658843054586905
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3778694822566471
        w_xy: -0.5946451770049835
        w_out: 1.7433768352430545
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.961795850468997
        w_xy: 0.8645016141176901
        w_out: 0.7824701844662535
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.16634544274494165
        w_xy: 0.4045186823924353
        w_out: -1.9154624749711358
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.8667304774185682
      - from: 1
        to: 0
        weight: 0.5910603782503661
      - from: 0
        to: 2
        weight: -0.8667304774185682
      - from: 2
        to: 0
        weight: 0.7367408556689325
      - from: 1
        to: 2
        weight: 0.5910603782503661
      - from: 2
        to: 1
        weight: 0.7367408556689325
      - from: 1
        to: 3
        weight: 0.5910603782503661
      - from: 3
        to: 1
        weight: -0.7530889436558134
      - from: 2
        to: 3
        weight: 0.7367408556689325
      - from: 3
        to: 2
        weight: -0.7530889436558134
      - from: 2
        to: 4
        weight: 0.7367408556689325
      - from: 4
        to: 2
        weight: -0.5711169185350765
      - from: 3
        to: 4
        weight: -0.7530889436558134
      - from: 4
        to: 3
        weight: -0.5711169185350765
      - from: 3
        to: 5
        weight: -0.7530889436558134
      - from: 5
        to: 3
        weight: 0.8786924774858981
      - from: 4
        to: 5
        weight: -0.5711169185350765
      - from: 5
        to: 4
        weight: 0.8786924774858981
      - from: 4
        to: 6
        weight: -0.5711169185350765
      - from: 6
        to: 4
        weight: 0.3778694822566471
      - from: 5
        to: 6
        weight: 0.8786924774858981
      - from: 6
        to: 5
        weight: 0.3778694822566471
      - from: 5
        to: 7
        weight: 0.8786924774858981
      - from: 7
        to: 5
        weight: -0.961795850468997
      - from: 6
        to: 7
        weight: 0.3778694822566471
      - from: 7
        to: 6
        weight: -0.961795850468997
      - from: 6
        to: 8
        weight: 0.3778694822566471
      - from: 8
        to: 6
        weight: -0.16634544274494165
      - from: 7
        to: 8
        weight: -0.961795850468997
      - from: 8
        to: 7
        weight: -0.16634544274494165
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 15066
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
                    attachment:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        rotation: 1
    servo:
      range: 1.0471975511965979
      effort: 0.948013269
      velocity: 6.338968228
      armature: 0.002
      kp: 5.0
      kd: 0.05
  brain:
    weights:
      oscillators:
      - w_yx: 0.3075420529121959
        w_xy: -0.7407127076710788
        w_out: 1.6801555975467386
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3744604950289209
        w_xy: -0.7866330573852456
        w_out: 1.5987094928755903
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4394811111590643
        w_xy: -0.8285666243064906
        w_out: 1.5091608714881162
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5022743663674469
        w_xy: -0.866300882376471
        w_out: 1.411963580193232
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5625220143421144
        w_xy: -0.8996445883091789
        w_out: 1.3076102304885238
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6199187103178027
        w_xy: -0.92842875084266
        w_out: 1.196629701925995
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6741735586122812
        w_xy: -0.952507487213886
        w_out: 1.0795844616654993
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7250115869324603
        w_xy: -0.9717587625160641
        w_out: 0.9570677138007087
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7721751399781586
        w_xy: -0.9860850081911533
        w_out: 0.8297003929054312
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9765682154404263
      - from: 1
        to: 0
        weight: 0.6111144258584809
      - from: 0
        to: 2
        weight: 0.6790139374548383
      - from: 2
        to: 0
        weight: -0.9983902659295671
      - from: 1
        to: 2
        weight: -0.9894046862679683
      - from: 2
        to: 1
        weight: 0.5532508252922222
      - from: 1
        to: 3
        weight: 0.6250632501655343
      - from: 3
        to: 1
        weight: -0.999895483683613
      - from: 2
        to: 3
        weight: -0.9972266950901107
      - from: 3
        to: 2
        weight: 0.4925832606035098
      - from: 2
        to: 4
        weight: 0.5679446418400474
      - from: 4
        to: 2
        weight: -0.9963330703844702
      - from: 3
        to: 4
        weight: -0.9999945987086873
      - from: 4
        to: 3
        weight: 0.429419204763024
      - from: 3
        to: 5
        weight: 0.5079475987676817
      - from: 5
        to: 3
        weight: -0.9877210809154275
      - from: 4
        to: 5
        weight: -0.9976943689431946
      - from: 5
        to: 4
        weight: 0.3640787833599317
      - from: 4
        to: 6
        weight: 0.44537619560777747
      - from: 6
        to: 4
        weight: -0.9741031622235667
      - from: 5
        to: 6
        weight: -0.9903376637278659
      - from: 6
        to: 5
        weight: 0.2968931521539455
      - from: 5
        to: 7
        weight: 0.38054755429044007
      - from: 7
        to: 5
        weight: -0.955548332110016
      - from: 6
        to: 7
        weight: -0.9779617680273872
      - from: 7
        to: 6
        weight: 0.22820281872469422
      - from: 6
        to: 8
        weight: 0.3137902367916384
      - from: 8
        to: 6
        weight: -0.9321506294366417
      - from: 7
        to: 8
        weight: -0.960629404870701
      - from: 8
        to: 7
        weight: 0.15835591672456148
    steering: 1.0
  target:
  - 5.0
  - 0.0
