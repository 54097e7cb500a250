source: runs/quick generation 30
physics:
  control_period: 0.016666666666666666
  steps_per_control: 1
  solver_iterations: 4
  friction: 1.0
  self_collision: true
  max_speed: 5.0
  max_penetration: 0.01
  refinements: 2
  refine: restart
  prediction_distance: 0.02
  stabilization_iterations: 1
  ccd: true
cases:
- name: individual 71
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
      right:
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
      - w_yx: 2.5113966360713267
        w_xy: -2.9736983997387076
        w_out: 0.44256877649366205
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9384115302328104
        w_xy: 2.620700290909355
        w_out: 0.30414998495838164
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9553111422960727
        w_xy: -1.9019299857613872
        w_out: -1.0084184103707032
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.714337314227239
        w_xy: -2.4432330147902532
        w_out: 1.655099147391191
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4048908192969556
        w_xy: 1.6338067886834762
        w_out: -1.9516774040551115
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.4676081779121668
        w_xy: -0.596349490298049
        w_out: 1.9758592584814687
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.369667139969278
        w_xy: -2.223542974475332
        w_out: 1.7747446026159328
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.0824624967525804
        w_xy: 1.0065218534157165
        w_out: -1.9998176962040932
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.2771098442214006
        w_xy: 0.4499177710822943
        w_out: 1.7491998166156881
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.206675268281867
      - from: 1
        to: 0
        weight: 0.13416051960879463
      - from: 0
        to: 2
        weight: -1.4292964308580878
      - from: 2
        to: 0
        weight: -2.354726649696527
      - from: 0
        to: 3
        weight: -2.9895851854900886
      - from: 3
        to: 0
        weight: 0.756751053041963
      - from: 0
        to: 6
        weight: 0.6381518148453698
      - from: 6
        to: 0
        weight: -2.9133811927924986
      - from: 1
        to: 2
        weight: 1.3067654587484896
      - from: 2
        to: 1
        weight: -1.2247432723403562
      - from: 3
        to: 4
        weight: 2.649626499610457
      - from: 4
        to: 3
        weight: 2.782541899137514
      - from: 3
        to: 5
        weight: -2.0136500949424985
      - from: 5
        to: 3
        weight: 2.535059771415881
      - from: 3
        to: 6
        weight: -2.9820598099205213
      - from: 6
        to: 3
        weight: 2.9033366597914094
      - from: 4
        to: 5
        weight: -2.981090568689298
      - from: 5
        to: 4
        weight: -2.176803054028205
      - from: 6
        to: 7
        weight: 0.7138214642883769
      - from: 7
        to: 6
        weight: 1.4008974540684704
      - from: 6
        to: 8
        weight: 1.0482639429144445
      - from: 8
        to: 6
        weight: -2.6671270254260193
      - from: 7
        to: 8
        weight: 0.7493001751545927
      - from: 8
        to: 7
        weight: -2.4890507336242123
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 107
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
      - w_yx: -0.5692038173799681
        w_xy: -0.7843238519153535
        w_out: -1.9986450559799214
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.6161833622892168
        w_xy: -2.5631036778033165
        w_out: -1.3982407969498765
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.912544568912695
        w_xy: -2.931978047203625
        w_out: -0.028695848771880226
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.6067807754687307
        w_xy: -1.6880374989501676
        w_out: 1.3566340378432065
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8670857403707474
        w_xy: 0.4844543604095572
        w_out: 1.9957101739852354
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.3495735811033225
        w_xy: 2.390458815425973
        w_out: 1.536991207948166
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.8238629499268777
        w_xy: 2.981525854306864
        w_out: 0.23280808475422515
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.7448090747941825
        w_xy: 1.9325228456706176
        w_out: -1.199437508893803
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.1558977073239662
        w_xy: -0.17951734265291358
        w_out: -1.9718996130363682
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.3983909296101373
      - from: 1
        to: 0
        weight: 1.5638839990560578
      - from: 0
        to: 2
        weight: 2.670754670347542
      - from: 2
        to: 0
        weight: -2.3608365356663885
      - from: 1
        to: 2
        weight: -2.9800382554945677
      - from: 2
        to: 1
        weight: -0.629635747744336
      - from: 1
        to: 3
        weight: 0.9950264535887269
      - from: 3
        to: 1
        weight: -0.4365190459301051
      - from: 2
        to: 3
        weight: -1.922433828377472
      - from: 3
        to: 2
        weight: -2.476807087325703
      - from: 2
        to: 4
        weight: -1.2280433468966785
      - from: 4
        to: 2
        weight: 1.7279177140672692
      - from: 3
        to: 4
        weight: 0.1926580378309657
      - from: 4
        to: 3
        weight: -2.961542776203837
      - from: 3
        to: 5
        weight: -2.7755942323310574
      - from: 5
        to: 3
        weight: 2.941865957145562
      - from: 4
        to: 5
        weight: 2.2017730677817138
      - from: 5
        to: 4
        weight: -1.8172006575974275
      - from: 4
        to: 6
        weight: -2.796353405417258
      - from: 6
        to: 4
        weight: 2.5375601665869483
      - from: 5
        to: 6
        weight: 2.9997424507200323
      - from: 6
        to: 5
        weight: 0.3267425090927777
      - from: 5
        to: 7
        weight: -1.2789017137972132
      - from: 7
        to: 5
        weight: 0.7373998282704428
      - from: 6
        to: 7
        weight: 2.1476212477978054
      - from: 7
        to: 6
        weight: 2.2909519996051664
      - from: 6
        to: 8
        weight: 0.9420449320883995
      - from: 8
        to: 6
        weight: -1.4683875045742272
      - from: 7
        to: 8
        weight: 0.11414209125034262
      - from: 8
        to: 7
        weight: 2.9949605264316785
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 110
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
      - w_yx: 1.8749982658217088
        w_xy: -2.0799839613237103
        w_out: 1.5028015426624464
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.34015098741975003
        w_xy: 0.06797941285042429
        w_out: 1.9953580718399673
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.3544250651093037
        w_xy: 2.1757977426316897
        w_out: 1.3095616995303845
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.329220414812868
        w_xy: -2.1478375736422093
        w_out: -1.3297630981333595
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.30005374256869644
        w_xy: -0.02765705853166708
        w_out: -1.9970084058035376
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.9063087939906231
        w_xy: 2.1088562519940544
        w_out: -1.484926212068011
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.603896948165215
        w_xy: -2.7284722651832087
        w_out: 0.9132928916519243
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.787475602086034
        w_xy: -1.9989519097140267
        w_out: 1.5503858479568855
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6707646316834815
        w_xy: -0.9336146528516225
        w_out: 1.9270194260773719
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.9706333622835768
      - from: 1
        to: 0
        weight: 2.7374682909617976
      - from: 0
        to: 2
        weight: 1.154593261490135
      - from: 2
        to: 0
        weight: -0.5010554135860104
      - from: 0
        to: 3
        weight: -2.95442677190542
      - from: 3
        to: 0
        weight: -2.776617117887668
      - from: 0
        to: 6
        weight: 1.6908536118249953
      - from: 6
        to: 0
        weight: -2.186489977272015
      - from: 1
        to: 2
        weight: -2.390566326358041
      - from: 2
        to: 1
        weight: 2.7999106476536735
      - from: 3
        to: 4
        weight: -2.814138477586094
      - from: 4
        to: 3
        weight: 2.414714440382418
      - from: 3
        to: 5
        weight: 0.5407702735779826
      - from: 5
        to: 3
        weight: -1.1172686064548996
      - from: 3
        to: 6
        weight: -0.2739175112407295
      - from: 6
        to: 3
        weight: -0.752613582177305
      - from: 4
        to: 5
        weight: -2.7207233500532957
      - from: 5
        to: 4
        weight: 2.9647362749194786
      - from: 6
        to: 7
        weight: 2.178854662381907
      - from: 7
        to: 6
        weight: 2.3054781774228816
      - from: 6
        to: 8
        weight: 1.6307801404394948
      - from: 8
        to: 6
        weight: 1.9369476855229704
      - from: 7
        to: 8
        weight: 1.1685405854067827
      - from: 8
        to: 7
        weight: 1.3417377574751788
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 124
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
      left:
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
      - w_yx: 0.4196537319938102
        w_xy: -1.4369884576225833
        w_out: 1.898516245979797
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.021429238817859
        w_xy: 1.1132816571441015
        w_out: 1.6947548276102304
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9965080219847215
        w_xy: 2.8561648300083093
        w_out: 0.26190379947485
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.798424755160737
        w_xy: 2.52766725850144
        w_out: -1.3608881177191816
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7039328199598667
        w_xy: 0.36602573380686865
        w_out: -1.9967210846908925
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.1215966565167625
        w_xy: -2.731751454015894
        w_out: 1.1386505998786787
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.5706554927646659
        w_xy: -2.368843376486873
        w_out: 1.489551694654139
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9337284831417132
        w_xy: -1.8762524993871634
        w_out: 1.7589069870412224
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.24568432287273465
        w_xy: -1.2809458077945233
        w_out: 1.9319705682379125
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.6181505212337015
      - from: 1
        to: 0
        weight: 1.3364977214814098
      - from: 0
        to: 2
        weight: -2.3117740702878895
      - from: 2
        to: 0
        weight: 2.1164795590693823
      - from: 0
        to: 5
        weight: 2.0999780006196773
      - from: 5
        to: 0
        weight: -2.974504842510524
      - from: 1
        to: 2
        weight: -2.797371473456261
      - from: 2
        to: 1
        weight: -1.2177063647862918
      - from: 1
        to: 3
        weight: -0.0002129149709771583
      - from: 3
        to: 1
        weight: -0.2892859991033369
      - from: 2
        to: 3
        weight: -0.9478504763028135
      - from: 3
        to: 2
        weight: -2.888791420311959
      - from: 2
        to: 4
        weight: 2.311502652992725
      - from: 4
        to: 2
        weight: -2.485252234119676
      - from: 3
        to: 4
        weight: 1.589081556981519
      - from: 4
        to: 3
        weight: -2.4648338999786
      - from: 5
        to: 6
        weight: 2.9143642923907103
      - from: 6
        to: 5
        weight: -1.3687103845549438
      - from: 5
        to: 7
        weight: 0.905205332270653
      - from: 7
        to: 5
        weight: -2.960596389713429
      - from: 6
        to: 7
        weight: 2.999962586488874
      - from: 7
        to: 6
        weight: -1.9515751192801918
      - from: 6
        to: 8
        weight: 1.5450472170100342
      - from: 8
        to: 6
        weight: -2.7669429052560592
      - from: 7
        to: 8
        weight: 2.921327334931446
      - from: 8
        to: 7
        weight: -2.427600487775961
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 133
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
      left:
        type: hinge
        attachment:
          type: hinge
      back:
        type: hinge
        attachment:
          type: hinge
      right:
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
      - w_yx: -1.4006091023525018
        w_xy: 2.0058689449243836
        w_out: 1.6403819592958064
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9288191290575414
        w_xy: 2.9987957307137068
        w_out: 0.18965136434930485
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.3909644987326097
        w_xy: 1.876294557360445
        w_out: -1.3948642011855645
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.7048997705906632
        w_xy: -1.0507289434654585
        w_out: 1.7729410538026174
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.2094314845911813
        w_xy: -1.6471822635598334
        w_out: 1.5238140942720915
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.844870691037624
        w_xy: -2.526351974183058
        w_out: 0.8632529701724415
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.5672693623263925
        w_xy: -2.8685004162843333
        w_out: -0.8163997538521368
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4709020073350075
        w_xy: 0.2666134415970125
        w_out: 1.9988225750931932
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.197228722732853
        w_xy: 0.9220245793980733
        w_out: 1.9643497946169712
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.9026556663994001
      - from: 1
        to: 0
        weight: -2.997817670519877
      - from: 0
        to: 2
        weight: -0.37549402223771644
      - from: 2
        to: 0
        weight: -1.5987360832009623
      - from: 0
        to: 3
        weight: 0.16504789430726657
      - from: 3
        to: 0
        weight: 0.19081141178754632
      - from: 0
        to: 5
        weight: -2.2459065740968915
      - from: 5
        to: 0
        weight: 2.997917482627019
      - from: 0
        to: 7
        weight: -2.949357317308065
      - from: 7
        to: 0
        weight: 2.615105472118194
      - from: 1
        to: 2
        weight: -2.7650496111186254
      - from: 2
        to: 1
        weight: -2.0276558200133894
      - from: 3
        to: 4
        weight: 2.9100917360162137
      - from: 4
        to: 3
        weight: 0.3201770833915255
      - from: 3
        to: 5
        weight: -0.876831524074156
      - from: 5
        to: 3
        weight: 2.5125823752183125
      - from: 3
        to: 7
        weight: -2.2287127560506694
      - from: 7
        to: 3
        weight: 2.998768021365493
      - from: 5
        to: 6
        weight: 2.6282500873062764
      - from: 6
        to: 5
        weight: 2.2476611983149137
      - from: 5
        to: 7
        weight: 1.9486983683687669
      - from: 7
        to: 5
        weight: 1.9290037591492974
      - from: 7
        to: 8
        weight: -1.6019357822559361
      - from: 8
        to: 7
        weight: 1.8277823497340813
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 136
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
      right:
        type: hinge
        rotation: 1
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
      - w_yx: -2.61378144446344
        w_xy: 2.318583075694577
        w_out: -1.1296898438281728
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.4462079997154726
        w_xy: -1.8804064169553572
        w_out: -1.6616268721533105
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.6427532675282923
        w_xy: -2.356253177099604
        w_out: 1.096402543696172
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.369339084092666
        w_xy: 2.652737843893903
        w_out: 1.0845341118793
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.888943431763964
        w_xy: 2.9854530759886866
        w_out: 0.3693311903003972
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.5837606602575116
        w_xy: -2.279982481973938
        w_out: 1.1625237775357706
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.5503301386192243
        w_xy: -1.9725292842850237
        w_out: -1.6157070546180288
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.4056941324923994
        w_xy: 0.9153877926616678
        w_out: 1.9505383913813954
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.7473103277448369
        w_xy: -0.23175054843824527
        w_out: 1.9729873474503583
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.9703562556898535
      - from: 1
        to: 0
        weight: 2.7464915423939633
      - from: 0
        to: 2
        weight: -2.102091688903019
      - from: 2
        to: 0
        weight: -0.6829273270071322
      - from: 0
        to: 3
        weight: 1.2999385503670475
      - from: 3
        to: 0
        weight: 1.682719246197682
      - from: 0
        to: 5
        weight: 0.7413083186390784
      - from: 5
        to: 0
        weight: 2.144545798959727
      - from: 0
        to: 7
        weight: -2.852802017470843
      - from: 7
        to: 0
        weight: -0.9838230308104732
      - from: 1
        to: 2
        weight: -0.45042572939474396
      - from: 2
        to: 1
        weight: 1.2344227840443687
      - from: 3
        to: 4
        weight: -2.944955746831442
      - from: 4
        to: 3
        weight: -1.293128075896059
      - from: 3
        to: 5
        weight: -1.9599874032894542
      - from: 5
        to: 3
        weight: 2.2324370949790913
      - from: 3
        to: 7
        weight: 2.139397417213225
      - from: 7
        to: 3
        weight: -2.8919065043753784
      - from: 5
        to: 6
        weight: 1.123908771559456
      - from: 6
        to: 5
        weight: -0.33125880543291975
      - from: 5
        to: 7
        weight: 1.6888017524713068
      - from: 7
        to: 5
        weight: -2.9924882824773675
      - from: 7
        to: 8
        weight: 1.970374977915713
      - from: 8
        to: 7
        weight: -1.6950382940621618
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 139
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
      - w_yx: 0.5001695299809574
        w_xy: -2.093581466943342
        w_out: -1.7831767209308946
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.45724374850769034
        w_xy: -1.3099988065947907
        w_out: -1.9777094117323457
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.3680848037827529
        w_xy: -0.39298718843242797
        w_out: -1.9708039757679028
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.1395805950387254
        w_xy: 0.5640518486273763
        w_out: -1.7631637611012037
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.69315099009014
        w_xy: 1.4636398025744128
        w_out: -1.375937807947964
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.5528643571451295
        w_xy: 1.2038015260179744
        w_out: -1.5097272586805386
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.73814550475194
        w_xy: 2.8202458922081317
        w_out: 1.2109713601748502
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.3271541418096033
        w_xy: -0.837573091235538
        w_out: 1.6669802652458487
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.040342565372461
        w_xy: -2.9290105510155633
        w_out: -0.9945024433896523
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 1.2882251935052198
      - from: 1
        to: 0
        weight: -1.2488209856112629
      - from: 0
        to: 2
        weight: 1.9785369910426023
      - from: 2
        to: 0
        weight: -2.5659965757351033
      - from: 0
        to: 5
        weight: -1.8451427499489055
      - from: 5
        to: 0
        weight: -0.5602377229461878
      - from: 1
        to: 2
        weight: 0.3690267797244836
      - from: 2
        to: 1
        weight: -2.04460782404441
      - from: 1
        to: 3
        weight: 1.1672974642299456
      - from: 3
        to: 1
        weight: -2.9249913272458166
      - from: 2
        to: 3
        weight: -0.5877585832779973
      - from: 3
        to: 2
        weight: -2.6321426474933993
      - from: 2
        to: 4
        weight: 0.23716371909676504
      - from: 4
        to: 2
        weight: -2.9860632543660763
      - from: 3
        to: 4
        weight: -1.4846782312751632
      - from: 4
        to: 3
        weight: -2.9515825318445064
      - from: 5
        to: 6
        weight: -2.999999416679388
      - from: 6
        to: 5
        weight: -2.7641087940554097
      - from: 5
        to: 7
        weight: -2.550897129344494
      - from: 7
        to: 5
        weight: -0.6528937044653984
      - from: 6
        to: 7
        weight: -0.19291847593224853
      - from: 7
        to: 6
        weight: 0.9841330455386677
      - from: 6
        to: 8
        weight: 1.409942145104249
      - from: 8
        to: 6
        weight: 2.8795233156463333
      - from: 7
        to: 8
        weight: 2.9749476182966723
      - from: 8
        to: 7
        weight: 2.8919052765823663
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 152
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
      left:
        type: hinge
        attachment:
          type: hinge
      back:
        type: hinge
        attachment:
          type: hinge
      right:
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
      - w_yx: 1.3830741656077585
        w_xy: -2.998981629451611
        w_out: 1.0158858199770373
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.9663904606278146
        w_xy: -2.8978521070968646
        w_out: 0.5855896452445684
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.4410188257556915
        w_xy: -2.636550150548407
        w_out: 0.12292628424757288
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.7479777864830357
        w_xy: -2.2850637225594728
        w_out: -0.29102398740657937
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.6303698691302198
        w_xy: 0.14561628317596967
        w_out: -1.7452020191008801
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.023569320488243214
        w_xy: -2.7075266593180056
        w_out: 1.6873455089158096
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6774755741404414
        w_xy: -2.331051702547447
        w_out: 1.8913955580916213
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.8652355017942885
        w_xy: -1.2960683938693305
        w_out: 1.9874428902032548
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9996783088286865
        w_xy: 1.3526039077132817
        w_out: 1.035479794467982
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 2.488625418107717
      - from: 1
        to: 0
        weight: 0.641973853138176
      - from: 0
        to: 2
        weight: 2.9869318518847594
      - from: 2
        to: 0
        weight: -0.14343967625996795
      - from: 0
        to: 3
        weight: 1.627556047985721
      - from: 3
        to: 0
        weight: 2.6224636282763045
      - from: 0
        to: 5
        weight: -1.488360662117742
      - from: 5
        to: 0
        weight: 2.534302734039344
      - from: 0
        to: 7
        weight: -1.7269710745092837
      - from: 7
        to: 0
        weight: 1.227630082883755
      - from: 1
        to: 2
        weight: 2.8109918214700285
      - from: 2
        to: 1
        weight: 1.3084224252007348
      - from: 3
        to: 4
        weight: 2.9512089907252586
      - from: 4
        to: 3
        weight: 2.9873764794352167
      - from: 3
        to: 5
        weight: 0.1961141182286611
      - from: 5
        to: 3
        weight: 2.6741846321392124
      - from: 3
        to: 7
        weight: -0.08658253907883223
      - from: 7
        to: 3
        weight: 1.4798780374185168
      - from: 5
        to: 6
        weight: -1.415266159373783
      - from: 6
        to: 5
        weight: 0.804088353490388
      - from: 5
        to: 7
        weight: -0.25895640654598556
      - from: 7
        to: 5
        weight: -1.6357468308934773
      - from: 7
        to: 8
        weight: -2.860270099444621
      - from: 8
        to: 7
        weight: -2.511399476283916
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 159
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
      - w_yx: -0.12259379954418308
        w_xy: -2.6134679316238785
        w_out: -1.7471094285545068
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.949369101722
        w_xy: 0.8532180690401424
        w_out: -1.338495104534537
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.1926344945389964
        w_xy: 2.993948131531521
        w_out: 1.1502269861542616
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.4161196269442593
        w_xy: 1.710785272510153
        w_out: 1.9966819351323044
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.2604093448521345
        w_xy: 2.784929951423229
        w_out: 0.33493209848750993
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.4134432815715674
        w_xy: 1.713277568920055
        w_out: 1.9965644108547835
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.2643956853175053
        w_xy: 2.782667353732913
        w_out: 0.3309418454000574
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.11956123356248874
        w_xy: -2.6149568174155435
        w_out: -1.74612371314321
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9482525709782683
        w_xy: 0.8473969189790727
        w_out: -1.3414992344024583
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 0.7211329917058844
      - from: 1
        to: 0
        weight: -2.9851174134262095
      - from: 0
        to: 2
        weight: 1.507235040408021
      - from: 2
        to: 0
        weight: 0.47328100552266783
      - from: 0
        to: 3
        weight: -2.7702767177357224
      - from: 3
        to: 0
        weight: -1.8022368614807918
      - from: 0
        to: 5
        weight: -1.7140202428244784
      - from: 5
        to: 0
        weight: -0.22978534859847058
      - from: 0
        to: 7
        weight: 1.5111582749095338
      - from: 7
        to: 0
        weight: -1.715254739904657
      - from: 1
        to: 2
        weight: -2.6779407738206262
      - from: 2
        to: 1
        weight: -0.37464544484084555
      - from: 3
        to: 4
        weight: 2.9231813982261308
      - from: 4
        to: 3
        weight: -2.9727309972658675
      - from: 3
        to: 5
        weight: -0.23128533827020287
      - from: 5
        to: 3
        weight: 2.6161368100750537
      - from: 3
        to: 7
        weight: -2.8102314253604255
      - from: 7
        to: 3
        weight: -2.954762970321768
      - from: 5
        to: 6
        weight: 2.0974810930831564
      - from: 6
        to: 5
        weight: -2.7246185448122127
      - from: 5
        to: 7
        weight: -1.8046622710467877
      - from: 7
        to: 5
        weight: -2.7691105204230517
      - from: 7
        to: 8
        weight: 2.1781116103796827
      - from: 8
        to: 7
        weight: -2.35815519105983
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 168
  body:
    core:
      front:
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
      - w_yx: 1.7826011148540926
        w_xy: -2.978280977581738
        w_out: -1.0066873581649292
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6120400314400916
        w_xy: -2.5556613891624567
        w_out: -1.6364071277531782
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.029855310110125384
        w_xy: -2.1607661736649666
        w_out: -1.8443657227864567
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6703706995225978
        w_xy: -1.6659974720266
        w_out: -1.9670752812981267
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.2799006636798864
        w_xy: -1.0942241516279538
        w_out: -1.99886400430284
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9916732538420066
        w_xy: 2.2162167522249376
        w_out: -0.6528856772780843
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.6186692999570114
        w_xy: 0.7253757768401516
        w_out: 1.9735387534229534
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.4527331436978872
        w_xy: -2.905863413180271
        w_out: -1.2234444332930305
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9998466066692684
        w_xy: 2.0373564015375973
        w_out: -0.8103563103030438
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.710222873291151
      - from: 1
        to: 0
        weight: 0.8461336053002337
      - from: 0
        to: 5
        weight: -1.299223639565149
      - from: 5
        to: 0
        weight: -1.5964744338738988
      - from: 1
        to: 2
        weight: -2.699844291608536
      - from: 2
        to: 1
        weight: 2.9025034211926237
      - from: 1
        to: 3
        weight: -1.9253835012319036
      - from: 3
        to: 1
        weight: 1.9707905437591768
      - from: 1
        to: 5
        weight: 2.9397819816717217
      - from: 5
        to: 1
        weight: 0.209132264489248
      - from: 2
        to: 3
        weight: -2.917026583396315
      - from: 3
        to: 2
        weight: 2.67327715400537
      - from: 2
        to: 4
        weight: -1.3891368245178204
      - from: 4
        to: 2
        weight: 2.4087058978243943
      - from: 3
        to: 4
        weight: -2.999380027157815
      - from: 4
        to: 3
        weight: 2.3204884615796537
      - from: 5
        to: 6
        weight: -2.9585569870545303
      - from: 6
        to: 5
        weight: 2.174607118775684
      - from: 5
        to: 7
        weight: -2.754527942663766
      - from: 7
        to: 5
        weight: 0.07088689313639909
      - from: 6
        to: 7
        weight: 0.9692226295977606
      - from: 7
        to: 6
        weight: 0.784468999855673
      - from: 6
        to: 8
        weight: 0.263784970230914
      - from: 8
        to: 6
        weight: -2.6723154208548467
      - from: 7
        to: 8
        weight: 2.0370743961467
      - from: 8
        to: 7
        weight: -2.9204363064143197
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 169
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
      - w_yx: 2.825779927432297
        w_xy: -0.4826080818315124
        w_out: 1.016885404191044
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.935638933118314
        w_xy: 0.07982129410854874
        w_out: -1.2393624819249092
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.992107794555934
        w_xy: 0.324417194761468
        w_out: 1.4392994097310952
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9941595187373697
        w_xy: -0.7227555435871661
        w_out: -1.6130599565677881
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9417567911793014
        w_xy: 1.1079492163789137
        w_out: 1.7574839583713382
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.07223949253163622
        w_xy: 2.9631864442774134
        w_out: 1.3173085603768988
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.727808045679441
        w_xy: 1.719030187372812
        w_out: 1.9298306705414165
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.3172251610021117
        w_xy: -1.457375990499049
        w_out: 0.3731557601854651
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.6979996706863777
        w_xy: -2.9956406958438486
        w_out: -1.6029592469315508
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.907920396900584
      - from: 1
        to: 0
        weight: 2.86459939374362
      - from: 0
        to: 2
        weight: 2.9643453435629463
      - from: 2
        to: 0
        weight: 2.8986304453159204
      - from: 0
        to: 5
        weight: -0.06447211684383838
      - from: 5
        to: 0
        weight: 2.776947376509643
      - from: 1
        to: 2
        weight: 2.9807178272102046
      - from: 2
        to: 1
        weight: -2.9584503061332272
      - from: 1
        to: 3
        weight: -2.9994374312247785
      - from: 3
        to: 1
        weight: -2.9763163848492247
      - from: 2
        to: 3
        weight: -2.999305268354204
      - from: 3
        to: 2
        weight: 2.998496206327962
      - from: 2
        to: 4
        weight: 2.9799790783298667
      - from: 4
        to: 2
        weight: 2.9998723837678036
      - from: 3
        to: 4
        weight: 2.9633446725731343
      - from: 4
        to: 3
        weight: -2.9840087839202245
      - from: 5
        to: 6
        weight: 2.721926208856697
      - from: 6
        to: 5
        weight: 0.08629460248796232
      - from: 5
        to: 7
        weight: 2.334982893583774
      - from: 7
        to: 5
        weight: 0.10034781699170628
      - from: 6
        to: 7
        weight: 2.3261295738982932
      - from: 7
        to: 6
        weight: 2.733629966462773
      - from: 6
        to: 8
        weight: -0.6706210561595979
      - from: 8
        to: 6
        weight: 2.739391843328767
      - from: 7
        to: 8
        weight: -0.6843178789109381
      - from: 8
        to: 7
        weight: 2.3082698504797956
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 181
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
      right:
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
      - w_yx: 1.08358003694168
        w_xy: 1.8264614693648693
        w_out: -1.9797244529479243
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.8176338560933867
        w_xy: -0.5848475027983912
        w_out: -1.5189823692366522
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.632304473648446
        w_xy: -2.5977560689119557
        w_out: -0.023503555368178008
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6538389896897367
        w_xy: -2.8410630419255227
        w_out: 1.4879859723316615
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.7700241709917364
        w_xy: -1.1490267603298663
        w_out: 1.985853636662545
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.9780301357133807
        w_xy: 2.9550793435334093
        w_out: -0.6646943709437763
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.4552651018893483
        w_xy: 2.7489859325596475
        w_out: -0.1998206243993392
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.7932516324026224
        w_xy: 2.3869859392485573
        w_out: 0.27638579222595355
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9728210861102093
        w_xy: 1.8896099094624503
        w_out: 0.7369172052936904
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.896462393008913
      - from: 1
        to: 0
        weight: 0.7259543958419491
      - from: 0
        to: 2
        weight: -0.47033626274774687
      - from: 2
        to: 0
        weight: -2.2703326140144844
      - from: 0
        to: 5
        weight: 2.341771281540603
      - from: 5
        to: 0
        weight: -1.555798406022776
      - from: 1
        to: 2
        weight: -1.322508462754012
      - from: 2
        to: 1
        weight: -1.7096592299454971
      - from: 1
        to: 3
        weight: -2.5376301926381952
      - from: 3
        to: 1
        weight: -0.02277165996191413
      - from: 2
        to: 3
        weight: 1.1523434042182263
      - from: 3
        to: 2
        weight: -2.9806463023872993
      - from: 2
        to: 4
        weight: -2.876280511478571
      - from: 4
        to: 2
        weight: 2.240301437909072
      - from: 3
        to: 4
        weight: 2.8422144378064673
      - from: 4
        to: 3
        weight: -2.2212054573297624
      - from: 5
        to: 6
        weight: -1.4915918555953604
      - from: 6
        to: 5
        weight: -2.748294765928166
      - from: 5
        to: 7
        weight: -0.9459374234252893
      - from: 7
        to: 5
        weight: -2.999006571391968
      - from: 6
        to: 7
        weight: -2.0647614867450916
      - from: 7
        to: 6
        weight: -2.9547814698841823
      - from: 6
        to: 8
        weight: -1.592286902336247
      - from: 8
        to: 6
        weight: -2.8957096259330797
      - from: 7
        to: 8
        weight: -2.5208297886637805
      - from: 8
        to: 7
        weight: -2.993690058918973
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 188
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
      right:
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
      - w_yx: -1.9740829807797962
        w_xy: 2.126101503471582
        w_out: 1.4593832171206884
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.0967475985731627
        w_xy: -2.2406022350429438
        w_out: -1.3810096194306667
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.212912468569665
        w_xy: 2.348157281091271
        w_out: 1.2983550037309206
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.322217489077355
        w_xy: -2.448433229681776
        w_out: -1.2116755926381628
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.424323823382316
        w_xy: 2.5411192334924655
        w_out: 1.1212400853089641
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.463816288729786
        w_xy: 2.576665120992574
        w_out: 1.083352797802702
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.8606074264339685
        w_xy: -2.916438319165186
        w_out: -0.5359785531793411
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.999963843172387
        w_xy: 2.993752405342802
        w_out: -0.05963002377719525
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.8693444331902525
        w_xy: -2.8016496508913074
        w_out: 0.6498723144022276
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -1.5002542864580009
      - from: 1
        to: 0
        weight: 2.471907051548002
      - from: 0
        to: 2
        weight: -0.9698494271521513
      - from: 2
        to: 0
        weight: -2.8158149267122194
      - from: 0
        to: 5
        weight: -1.9701794523709455
      - from: 5
        to: 0
        weight: -2.4667680549955975
      - from: 1
        to: 2
        weight: 1.6425175912679226
      - from: 2
        to: 1
        weight: -2.5626844590158884
      - from: 1
        to: 3
        weight: 1.1263465203232774
      - from: 3
        to: 1
        weight: 2.869052761968486
      - from: 2
        to: 3
        weight: -1.7796892245278586
      - from: 3
        to: 2
        weight: 2.6455177521431255
      - from: 2
        to: 4
        weight: -1.2793520304736516
      - from: 4
        to: 2
        weight: -2.9133967659494147
      - from: 3
        to: 4
        weight: 1.9113439652805109
      - from: 4
        to: 3
        weight: -2.7201501544274476
      - from: 5
        to: 6
        weight: -2.0828219145001503
      - from: 6
        to: 5
        weight: 2.981931483400201
      - from: 5
        to: 7
        weight: -1.6218858471392053
      - from: 7
        to: 5
        weight: -2.7775208316939435
      - from: 6
        to: 7
        weight: 2.6294891525636914
      - from: 7
        to: 6
        weight: -2.9452640675532167
      - from: 6
        to: 8
        weight: 2.2974473127068316
      - from: 8
        to: 6
        weight: 2.3162794244719414
      - from: 7
        to: 8
        weight: -2.939520702689937
      - from: 8
        to: 7
        weight: 2.6435434233622632
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 200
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
      - w_yx: -2.2018278096926043
        w_xy: 0.057226924607772345
        w_out: -1.824876698376925
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.3961406161297303
        w_xy: -2.96197303562737
        w_out: -0.48147625262526994
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.3510993985089854
        w_xy: 0.9943952538260048
        w_out: 1.9958205589589213
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.87583643903233
        w_xy: 2.6089218462767496
        w_out: -0.2271220832575367
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.33005925247880546
        w_xy: -1.920669748004142
        w_out: -1.9151828836348046
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.9674570031275076
        w_xy: -0.2689328137540452
        w_out: -1.9029814329080397
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.7294440496749965
        w_xy: -2.789239290741921
        w_out: -0.05088076893736015
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.420563240484826
        w_xy: 1.8497151206419002
        w_out: 1.9318177609936207
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.967795392169172
        w_xy: 1.7409258867256299
        w_out: -1.0439637454241661
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -1.9153730350885954
      - from: 1
        to: 0
        weight: 2.1385176884175072
      - from: 0
        to: 2
        weight: -1.5957866205560616
      - from: 2
        to: 0
        weight: 2.001519726340675
      - from: 0
        to: 5
        weight: -2.996963878935741
      - from: 5
        to: 0
        weight: 0.22901999100654308
      - from: 1
        to: 2
        weight: 2.612315707489774
      - from: 2
        to: 1
        weight: 1.6909342395349198
      - from: 1
        to: 3
        weight: 2.7833036202613006
      - from: 3
        to: 1
        weight: -2.5545249953798423
      - from: 2
        to: 3
        weight: 0.9878935806764486
      - from: 3
        to: 2
        weight: -2.7388688486674626
      - from: 2
        to: 4
        weight: 0.607599428716265
      - from: 4
        to: 2
        weight: -1.0945583501930045
      - from: 3
        to: 4
        weight: -2.963058535623477
      - from: 4
        to: 3
        weight: -0.718523218085484
      - from: 5
        to: 6
        weight: -2.9428730435907373
      - from: 6
        to: 5
        weight: 2.91955204023665
      - from: 5
        to: 7
        weight: -2.6820004572991065
      - from: 7
        to: 5
        weight: -2.773223287372399
      - from: 6
        to: 7
        weight: 1.3927080578388868
      - from: 7
        to: 6
        weight: -1.4891156423405767
      - from: 6
        to: 8
        weight: -0.5290987497586908
      - from: 8
        to: 6
        weight: -0.3114631133438011
      - from: 7
        to: 8
        weight: 2.1535652693171796
      - from: 8
        to: 7
        weight: -2.0756059262781807
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 220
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
      left:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
      back:
        type: hinge
        attachment:
          type: hinge
      right:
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
      - w_yx: -0.29999001653299856
        w_xy: 0.014098635471691181
        w_out: 1.997251534038512
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.6866337682410886
        w_xy: 1.442467999081349
        w_out: 1.7057543155153985
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.6653409480828874
        w_xy: 2.5219557846909852
        w_out: 1.0016959464805517
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.6175062264349487
        w_xy: 1.3693074670989287
        w_out: 1.7339289872611452
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9981450426359655
        w_xy: 2.974439224961974
        w_out: 0.1656100318213634
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.3380395461998043
        w_xy: -2.506573595617316
        w_out: 1.1773873262190684
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.951380064543456
        w_xy: -2.989215724582377
        w_out: 0.26432181961403806
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9354067575952105
        w_xy: -2.9810612670257632
        w_out: 0.31894469381150287
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.1780380558956196
        w_xy: -1.971472368987195
        w_out: -1.443078254146803
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -1.01214111092562
      - from: 1
        to: 0
        weight: 2.589266604524694
      - from: 0
        to: 2
        weight: 2.1277410407025137
      - from: 2
        to: 0
        weight: -2.7492683982062687
      - from: 0
        to: 3
        weight: 0.21549804578596937
      - from: 3
        to: 0
        weight: 1.6882758973786485
      - from: 0
        to: 5
        weight: -2.5060310250111106
      - from: 5
        to: 0
        weight: 2.9332020739599987
      - from: 0
        to: 7
        weight: 2.5516450903400596
      - from: 7
        to: 0
        weight: -2.2770894724030253
      - from: 1
        to: 2
        weight: 0.45650099055136745
      - from: 2
        to: 1
        weight: 2.9984109687321805
      - from: 3
        to: 4
        weight: -0.2901960760558211
      - from: 4
        to: 3
        weight: -2.7175699338313266
      - from: 3
        to: 5
        weight: 2.989300178902371
      - from: 5
        to: 3
        weight: -2.9142355912908773
      - from: 3
        to: 7
        weight: -2.9952612266792746
      - from: 7
        to: 3
        weight: 2.2209719814011386
      - from: 5
        to: 6
        weight: -1.3030740630480246
      - from: 6
        to: 5
        weight: -2.896049383666734
      - from: 5
        to: 7
        weight: -2.2839720672163595
      - from: 7
        to: 5
        weight: -2.951735538814413
      - from: 7
        to: 8
        weight: 2.3318602513802977
      - from: 8
        to: 7
        weight: 1.0002904261441987
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 222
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
      - w_yx: -1.4583881100463651
        w_xy: 2.991202719693614
        w_out: 1.079047154834946
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.19540718985314157
        w_xy: 2.3892713786291475
        w_out: 1.8195220987132383
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.7868154965236105
        w_xy: 1.0245254377902544
        w_out: 1.9790843702491325
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.8077532572180792
        w_xy: -0.6673172777294177
        w_out: 1.5067910621657725
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9322691227994797
        w_xy: -2.146107860834651
        w_out: 0.553429663069183
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.7814045854827651
        w_xy: -2.9960195369806453
        w_out: -0.8550458740312974
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.5696951968197516
        w_xy: 2.771066097407865
        w_out: 1.549687086791729
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.7528397405284615
        w_xy: -2.0070438322550728
        w_out: -1.9428602116293288
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.928921139595412
        w_xy: 0.8525816701422584
        w_out: 1.9580793881548098
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 2.9904339932916564
      - from: 1
        to: 0
        weight: -2.8049399392346634
      - from: 0
        to: 2
        weight: -1.022762151964748
      - from: 2
        to: 0
        weight: 0.6474623980651982
      - from: 0
        to: 5
        weight: 1.1245307127816382
      - from: 5
        to: 0
        weight: 2.9972091141939012
      - from: 1
        to: 2
        weight: 2.642811431670012
      - from: 2
        to: 1
        weight: -2.9339405502979594
      - from: 1
        to: 3
        weight: -2.3881365030042083
      - from: 3
        to: 1
        weight: -1.0436277868010988
      - from: 2
        to: 3
        weight: 1.4514273942442621
      - from: 3
        to: 2
        weight: -2.1262318755698737
      - from: 2
        to: 4
        weight: -2.991058582175304
      - from: 4
        to: 2
        weight: -2.401522454564221
      - from: 3
        to: 4
        weight: -0.20334896300968539
      - from: 4
        to: 3
        weight: -0.6396883344060444
      - from: 5
        to: 6
        weight: -2.325375108258907
      - from: 6
        to: 5
        weight: -0.18012855137746908
      - from: 5
        to: 7
        weight: 2.723453160415692
      - from: 7
        to: 5
        weight: -2.0579041932979782
      - from: 6
        to: 7
        weight: 1.2837766514537452
      - from: 7
        to: 6
        weight: 1.4508857655628753
      - from: 6
        to: 8
        weight: -1.9173148222369625
      - from: 8
        to: 6
        weight: 2.796823223415244
      - from: 7
        to: 8
        weight: 0.007561056412062345
      - from: 8
        to: 7
        weight: -2.4393951883930427
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 226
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
      - w_yx: -0.5973831756457925
        w_xy: 2.643695667198561
        w_out: 1.6048304051559439
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.7809438768502592
        w_xy: -2.6420670746919654
        w_out: 0.10891479947196835
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.473797603480241
        w_xy: 0.27411424780988525
        w_out: -1.7251122423714222
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9399805065874145
        w_xy: -2.33718828690407
        w_out: 0.4727426950344296
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.1256014655741766
        w_xy: 2.858653450536017
        w_out: 1.3591543474731826
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.6969041486629024
        w_xy: -0.8198123288049666
        w_out: -1.9737469916594306
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.7847299119082276
        w_xy: 2.6372508569202
        w_out: -0.11566115759223929
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.06923218564529962
        w_xy: 2.3519817601590782
        w_out: 1.7902573236781902
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.730272430346677
        w_xy: -0.7872008817080891
        w_out: 1.5238631995460516
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.1100509320310562
      - from: 1
        to: 0
        weight: -2.9674894445346034
      - from: 0
        to: 2
        weight: 0.8113242173694339
      - from: 2
        to: 0
        weight: -1.4255545984048816
      - from: 0
        to: 3
        weight: -1.8741929712697256
      - from: 3
        to: 0
        weight: 2.342708032635265
      - from: 0
        to: 6
        weight: 0.8393236829751108
      - from: 6
        to: 0
        weight: 2.6825053422443546
      - from: 1
        to: 2
        weight: -2.4387167457084353
      - from: 2
        to: 1
        weight: 2.0058205787795766
      - from: 3
        to: 4
        weight: -2.997969738468081
      - from: 4
        to: 3
        weight: 0.44075905317197106
      - from: 3
        to: 5
        weight: 2.8881279616152833
      - from: 5
        to: 3
        weight: -2.6395150274065022
      - from: 3
        to: 6
        weight: -2.4901563791395636
      - from: 6
        to: 3
        weight: 2.9998471865253022
      - from: 4
        to: 5
        weight: 1.7474309572736835
      - from: 5
        to: 4
        weight: 2.2306471360471924
      - from: 6
        to: 7
        weight: -2.5804963069669267
      - from: 7
        to: 6
        weight: -0.5286673492359445
      - from: 6
        to: 8
        weight: -2.3151306050617415
      - from: 8
        to: 6
        weight: 2.2246283490149255
      - from: 7
        to: 8
        weight: 0.3918430921646384
      - from: 8
        to: 7
        weight: 2.507147620995504
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 252
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
      left:
        type: hinge
        attachment:
          type: hinge
      back:
        type: hinge
        attachment:
          type: hinge
      right:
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
      - w_yx: 2.9154605530583435
        w_xy: -1.7741213079305125
        w_out: -1.1093942749105479
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.9168671301856914
        w_xy: 0.020796195425338317
        w_out: -1.8834300225050526
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.16026304648128212
        w_xy: 1.8074900000235086
        w_out: -1.9126775615130138
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.7672646824887068
        w_xy: 2.9134466404018613
        w_out: -1.1141014448970425
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.2720089596995406
        w_xy: -2.1328884785175632
        w_out: 1.808795319435276
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.514974834634133
        w_xy: -2.826908773370138
        w_out: 1.2752141897403664
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3302927835837433
        w_xy: -1.6684618662111417
        w_out: 1.9428114602200786
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9717242870194194
        w_xy: 2.0080179326353402
        w_out: 0.936733155205638
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.33922956038529
        w_xy: -0.5788962399181542
        w_out: -1.711063310928021
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 1.150283548273252
      - from: 1
        to: 0
        weight: -1.982918240930411
      - from: 0
        to: 2
        weight: -2.5590667043190054
      - from: 2
        to: 0
        weight: -1.0695323394779654
      - from: 0
        to: 3
        weight: 2.77513884446397
      - from: 3
        to: 0
        weight: -2.8539979177948034
      - from: 0
        to: 5
        weight: -2.991983496829358
      - from: 5
        to: 0
        weight: -2.2348430014266913
      - from: 0
        to: 7
        weight: -2.550522131188158
      - from: 7
        to: 0
        weight: 2.9520065503540396
      - from: 1
        to: 2
        weight: 2.5768236784847725
      - from: 2
        to: 1
        weight: -2.934723796114413
      - from: 3
        to: 4
        weight: 2.9626930290481845
      - from: 4
        to: 3
        weight: 2.5372068428003947
      - from: 3
        to: 5
        weight: 2.434032193837993
      - from: 5
        to: 3
        weight: -0.6337527616656453
      - from: 3
        to: 7
        weight: 2.9999841252476114
      - from: 7
        to: 3
        weight: 2.0756233506619104
      - from: 5
        to: 6
        weight: 2.792806380907936
      - from: 6
        to: 5
        weight: -2.9969331372314225
      - from: 5
        to: 7
        weight: 2.746771598221111
      - from: 7
        to: 5
        weight: -2.646720801284079
      - from: 7
        to: 8
        weight: 1.717286189638515
      - from: 8
        to: 7
        weight: 0.6091771790961932
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 311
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
      - w_yx: -1.8048745040236502
        w_xy: 0.7833761914615426
        w_out: -1.7966443990816154
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.7815739410522649
        w_xy: -2.5519040935411823
        w_out: -1.354881683985896
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.821774287549653
        w_xy: -2.239970644548582
        w_out: 1.023295137846444
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.3296829003491775
        w_xy: 1.41574750100743
        w_out: 1.9102056829827831
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.5153721202183337
        w_xy: -1.7262180942964702
        w_out: 1.3879897237706111
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.19994995624746514
        w_xy: 0.9284407711553577
        w_out: 1.9846502489847735
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9259022861633275
        w_xy: -2.4691030734494763
        w_out: 0.8034332870983908
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.1982407572891063
        w_xy: 1.2805428656280755
        w_out: -1.6140768485131995
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.8354459821704265
        w_xy: -1.8477737636140796
        w_out: -1.7805149711932335
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.99619345960535
      - from: 1
        to: 0
        weight: 2.9945891876759334
      - from: 0
        to: 2
        weight: -2.036770445876471
      - from: 2
        to: 0
        weight: -1.5046657707795668
      - from: 0
        to: 3
        weight: 2.997063916564449
      - from: 3
        to: 0
        weight: 2.5099418672587497
      - from: 0
        to: 5
        weight: 2.679354058983382
      - from: 5
        to: 0
        weight: 2.9099262325189756
      - from: 0
        to: 7
        weight: -2.746013644371475
      - from: 7
        to: 0
        weight: -0.9195670389738552
      - from: 1
        to: 2
        weight: -0.7102992625458703
      - from: 2
        to: 1
        weight: 1.0272453532280825
      - from: 3
        to: 4
        weight: -2.991569744006566
      - from: 4
        to: 3
        weight: 2.069919642507528
      - from: 3
        to: 5
        weight: 1.1701773164549452
      - from: 5
        to: 3
        weight: -1.2889714412428506
      - from: 3
        to: 7
        weight: 1.386191217249109
      - from: 7
        to: 3
        weight: 2.787945447780502
      - from: 5
        to: 6
        weight: -2.1690981148541066
      - from: 6
        to: 5
        weight: 2.3843168206923187
      - from: 5
        to: 7
        weight: 2.181771346338647
      - from: 7
        to: 5
        weight: 2.9736763247116245
      - from: 7
        to: 8
        weight: -2.4112090138521145
      - from: 8
        to: 7
        weight: 2.9858652510666985
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 336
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
      left:
        type: hinge
        rotation: 1
      right:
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
      - w_yx: -2.54033011541772
        w_xy: -1.2592000178622118
        w_out: -1.9174160356025924
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.917133447485492
        w_xy: -2.949941050219138
        w_out: -1.0258473437639626
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9945166483600714
        w_xy: -0.20168171277005842
        w_out: 1.4093917675206629
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5658231910339259
        w_xy: 2.8500634172181263
        w_out: 1.7238120316757823
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.714307400623372
        w_xy: 1.6131016382794345
        w_out: -0.5557186054986014
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.9100134732756984
        w_xy: -2.0512167037082576
        w_out: -1.9990172457206665
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.113972260191656
        w_xy: 2.3806201000385836
        w_out: 0.13456265012956595
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.234508463692754
        w_xy: 2.2701098127789985
        w_out: 0.017966062968981657
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.29194915937887
        w_xy: 2.2119326251959506
        w_out: -0.04037998920230411
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.8344231763071948
      - from: 1
        to: 0
        weight: 1.5367334343030836
      - from: 0
        to: 2
        weight: -2.982945825495407
      - from: 2
        to: 0
        weight: 2.611332706956884
      - from: 0
        to: 6
        weight: -2.984804878474941
      - from: 6
        to: 0
        weight: -2.975738093445899
      - from: 0
        to: 7
        weight: 0.31715508111351015
      - from: 7
        to: 0
        weight: 0.8161517971382555
      - from: 1
        to: 2
        weight: 0.25043128670480413
      - from: 2
        to: 1
        weight: 2.876798028122825
      - from: 1
        to: 3
        weight: -0.42913253348271874
      - from: 3
        to: 1
        weight: -0.7842150695990199
      - from: 2
        to: 3
        weight: 2.9584427703592873
      - from: 3
        to: 2
        weight: -0.11207388671945002
      - from: 2
        to: 4
        weight: 2.7704290776986067
      - from: 4
        to: 2
        weight: -2.999694863542561
      - from: 3
        to: 4
        weight: 1.2146607001394607
      - from: 4
        to: 3
        weight: -2.93229971130976
      - from: 3
        to: 5
        weight: 1.8011156194910511
      - from: 5
        to: 3
        weight: -0.7013059455735599
      - from: 4
        to: 5
        weight: -2.3569135887443076
      - from: 5
        to: 4
        weight: -1.3400714287513429
      - from: 6
        to: 7
        weight: -1.64971124844394
      - from: 7
        to: 6
        weight: 2.4175581719414967
      - from: 7
        to: 8
        weight: -2.9625398994899226
      - from: 8
        to: 7
        weight: 0.057710288826983536
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 339
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
      left:
        type: hinge
        attachment:
          type: hinge
      back:
        type: hinge
        attachment:
          type: hinge
      right:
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
      - w_yx: -2.940815060558573
        w_xy: 1.5982481346147792
        w_out: 0.7880240288572739
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.3668880350192237
        w_xy: 2.6533475301997234
        w_out: -1.7727370995146194
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9967932374710866
        w_xy: -1.1934119358869648
        w_out: -1.058500527145928
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.904162352549462
        w_xy: -1.7341259001702465
        w_out: -0.686756705603771
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6885032024504696
        w_xy: 2.4853764176265116
        w_out: -1.862918977810245
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.8163766909826515
        w_xy: -1.965878193899444
        w_out: -0.49920286226135047
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.2452952536415234
        w_xy: 2.1095486730206883
        w_out: -1.9691365668175185
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.8684736463426264
        w_xy: 1.839561556578515
        w_out: 0.6039233014368295
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.9411046685284019
        w_xy: 2.328997478948875
        w_out: -1.9193971035882271
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.483496463874904
      - from: 1
        to: 0
        weight: 2.3815826240558846
      - from: 0
        to: 2
        weight: -0.5391637453712819
      - from: 2
        to: 0
        weight: -0.19337419582672805
      - from: 0
        to: 3
        weight: -2.852824703679705
      - from: 3
        to: 0
        weight: 2.9715288454871875
      - from: 0
        to: 5
        weight: 0.6465673089178776
      - from: 5
        to: 0
        weight: 0.981849907985197
      - from: 0
        to: 7
        weight: 0.3044570974001956
      - from: 7
        to: 0
        weight: -1.1530735486596786
      - from: 1
        to: 2
        weight: -1.8674838103116256
      - from: 2
        to: 1
        weight: 2.0006677238435095
      - from: 3
        to: 4
        weight: 2.732476312266938
      - from: 4
        to: 3
        weight: 2.3694831398937186
      - from: 3
        to: 5
        weight: -0.4665242418178549
      - from: 5
        to: 3
        weight: 1.3021762101296592
      - from: 3
        to: 7
        weight: -0.12169364096119373
      - from: 7
        to: 3
        weight: -1.4647365603604108
      - from: 5
        to: 6
        weight: 1.2358095828144933
      - from: 6
        to: 5
        weight: -1.0749889457666792
      - from: 5
        to: 7
        weight: 2.916756823234705
      - from: 7
        to: 5
        weight: -2.7480346547321375
      - from: 7
        to: 8
        weight: -1.6805954906119513
      - from: 8
        to: 7
        weight: -1.0564692941897835
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 351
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
      left:
        type: hinge
        attachment:
          type: hinge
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
      - w_yx: 1.3069591657053654
        w_xy: -2.9580895036954176
        w_out: 1.2003033872319822
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.6845626298575301
        w_xy: 1.98371462920859
        w_out: -1.9397270817698653
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.37070996161647
        w_xy: -0.12443052244201444
        w_out: 1.8138638154276898
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.1406803781344874
        w_xy: 2.9534169129403987
        w_out: -0.5908258077567929
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.3248247998273661
        w_xy: 2.9613359509527446
        w_out: -1.1896758437192119
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9126349988088873
        w_xy: -1.1021286588798174
        w_out: -1.3161631413467099
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.8105179821159472
        w_xy: -0.9002871256977902
        w_out: 1.9706430668553263
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9844450909036264
        w_xy: 1.9781302225318003
        w_out: 0.7315492407455764
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.91733377339509
        w_xy: 1.1205943522912047
        w_out: 1.3061551614087168
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.04155670960339112
      - from: 1
        to: 0
        weight: -0.6967801965329754
      - from: 0
        to: 2
        weight: -1.3812620252007277
      - from: 2
        to: 0
        weight: 0.05410993300879666
      - from: 0
        to: 3
        weight: 1.2466283808853489
      - from: 3
        to: 0
        weight: 2.984077867273556
      - from: 0
        to: 5
        weight: 2.945558532228569
      - from: 5
        to: 0
        weight: 2.318872991735187
      - from: 0
        to: 7
        weight: -2.316593746999462
      - from: 7
        to: 0
        weight: -0.9993765154209727
      - from: 1
        to: 2
        weight: 1.9207693281924527
      - from: 2
        to: 1
        weight: -1.2956469685001206
      - from: 3
        to: 4
        weight: -1.5664060320456854
      - from: 4
        to: 3
        weight: 2.920647541180289
      - from: 3
        to: 5
        weight: 1.538520962482711
      - from: 5
        to: 3
        weight: -0.012559684571055097
      - from: 3
        to: 7
        weight: 1.0027605724112956
      - from: 7
        to: 3
        weight: 2.81618263623759
      - from: 5
        to: 6
        weight: 2.281833240782453
      - from: 6
        to: 5
        weight: -2.690432167552073
      - from: 5
        to: 7
        weight: -1.3037269860643037
      - from: 7
        to: 5
        weight: 1.6681262609980774
      - from: 7
        to: 8
        weight: 0.9685913786384766
      - from: 8
        to: 7
        weight: 1.337691112754926
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 368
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
      - w_yx: -1.8938782343882234
        w_xy: 2.9066896632658397
        w_out: 0.6267721056310198
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.09256346998555
        w_xy: -2.829484989348549
        w_out: -0.4560393368465519
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.2747909139717595
        w_xy: 2.7300267135742846
        w_out: 0.28171986664061777
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.4535020910999195
        w_xy: 2.9920891768218265
        w_out: 0.9521451278282724
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.2152746954604112
        w_xy: -2.999612358268092
        w_out: -1.1042263566417976
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.9674892921546853
        w_xy: 2.9835439039935663
        w_out: 1.2476229612946739
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9821190462832377
        w_xy: -1.5485554144110578
        w_out: 0.8871520112093355
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.1790109775987223
        w_xy: 0.9569708197898663
        w_out: 1.9406829922407036
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.16215238455362607
        w_xy: 2.7870190273981628
        w_out: 1.6243825314643974
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 1.609344606489606
      - from: 1
        to: 0
        weight: 2.700586925617212
      - from: 0
        to: 2
        weight: 2.9105077844671117
      - from: 2
        to: 0
        weight: 0.6486463954894154
      - from: 0
        to: 3
        weight: 0.12149649613930547
      - from: 3
        to: 0
        weight: 2.736452228827859
      - from: 0
        to: 6
        weight: -2.886964172820598
      - from: 6
        to: 0
        weight: 2.252583538556368
      - from: 1
        to: 2
        weight: -1.3787060491259746
      - from: 2
        to: 1
        weight: -2.574218809584198
      - from: 3
        to: 4
        weight: -2.9491185411989584
      - from: 4
        to: 3
        weight: -2.218571756429783
      - from: 3
        to: 5
        weight: -0.40946811651034687
      - from: 5
        to: 3
        weight: 2.4764783048193215
      - from: 3
        to: 6
        weight: 2.9460691344057635
      - from: 6
        to: 3
        weight: -0.6155645106370915
      - from: 4
        to: 5
        weight: 2.986265736877566
      - from: 5
        to: 4
        weight: 2.388759335783086
      - from: 6
        to: 7
        weight: 2.202246153020695
      - from: 7
        to: 6
        weight: 0.5244841105456404
      - from: 6
        to: 8
        weight: 0.5579348984198577
      - from: 8
        to: 6
        weight: -2.9124191424699895
      - from: 7
        to: 8
        weight: 2.978219888377961
      - from: 8
        to: 7
        weight: -1.9126723556588638
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 385
  body:
    core:
      front:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          attachment:
            type: hinge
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
      - w_yx: 1.5105580317666671
        w_xy: -2.1888764428319507
        w_out: -1.5642584514498146
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.386817273192788
        w_xy: 1.767191997649024
        w_out: -1.4289072184832223
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.0968143415173444
        w_xy: 2.6229387695959834
        w_out: 1.2132865181172314
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.5551084492126117
        w_xy: -0.7562612484032145
        w_out: 1.8422078258507735
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.22887179817399286
        w_xy: 1.0749706103207202
        w_out: 1.9511739561714285
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.8331690445296561
        w_xy: 1.6227581693733446
        w_out: 1.82085793568521
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9624896559279064
        w_xy: 2.703415673825236
        w_out: -0.5974460658061895
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.929796396867503
        w_xy: -2.9919345975984015
        w_out: -0.1432958387470903
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.006694657312006
        w_xy: -2.5607609412732137
        w_out: -1.277722752635558
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 1.6369525292455744
      - from: 1
        to: 0
        weight: -2.473817444275153
      - from: 0
        to: 2
        weight: 1.7593371917679368
      - from: 2
        to: 0
        weight: -1.8744933525188445
      - from: 0
        to: 3
        weight: -1.8559574825039764
      - from: 3
        to: 0
        weight: -1.8149635836527231
      - from: 0
        to: 5
        weight: 1.2469870461718093
      - from: 5
        to: 0
        weight: -1.11393003031072
      - from: 0
        to: 7
        weight: 2.9958558031694085
      - from: 7
        to: 0
        weight: 0.7664170384307089
      - from: 1
        to: 2
        weight: -2.2939704186141445
      - from: 2
        to: 1
        weight: -1.988088831524651
      - from: 3
        to: 4
        weight: 2.9786614328530554
      - from: 4
        to: 3
        weight: -2.818903276191714
      - from: 3
        to: 5
        weight: -1.5699901395963831
      - from: 5
        to: 3
        weight: 2.181682980601221
      - from: 3
        to: 7
        weight: -2.954361391814171
      - from: 7
        to: 3
        weight: -2.4162134253284213
      - from: 5
        to: 6
        weight: -0.6895537905056268
      - from: 6
        to: 5
        weight: -2.935462010377664
      - from: 5
        to: 7
        weight: -2.9865637360734176
      - from: 7
        to: 5
        weight: 0.4759992101114138
      - from: 7
        to: 8
        weight: 1.7972685958478447
      - from: 8
        to: 7
        weight: -1.202620038538482
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 410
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
      - w_yx: -2.977362648408177
        w_xy: 1.2073854514025366
        w_out: -0.988259157427576
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.4805498156636083
        w_xy: -2.9244833081253554
        w_out: -0.8062140569131595
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.2112561184074384
        w_xy: 2.2811490191808406
        w_out: 1.9499693919829229
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5068494988753324
        w_xy: -2.9778782964790764
        w_out: -1.3796883042507182
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.675669556439863
        w_xy: 2.0680009411101485
        w_out: -0.33928915852525077
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.684881995572607
        w_xy: 0.5110177238037281
        w_out: 1.7844168666336884
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.867894675539858
        w_xy: 1.6669525334711426
        w_out: -0.6705408812316547
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.4964446117836704
        w_xy: -2.976580617674392
        w_out: -1.3847732748387185
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.4234483357607512
        w_xy: 0.9978570528987597
        w_out: 1.9102711528821439
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.859298685004237
      - from: 1
        to: 0
        weight: 1.9342184575592885
      - from: 0
        to: 2
        weight: -2.6441226151350348
      - from: 2
        to: 0
        weight: 0.13946876708993527
      - from: 0
        to: 3
        weight: -2.909549209709153
      - from: 3
        to: 0
        weight: -0.5940787773414727
      - from: 0
        to: 6
        weight: 2.481947432067968
      - from: 6
        to: 0
        weight: 1.577057234996723
      - from: 1
        to: 2
        weight: 0.9765963566972626
      - from: 2
        to: 1
        weight: 0.6870294429040027
      - from: 3
        to: 4
        weight: 1.040852648340393
      - from: 4
        to: 3
        weight: -2.3812557423332033
      - from: 3
        to: 5
        weight: 1.539504684005976
      - from: 5
        to: 3
        weight: 2.9869394651430667
      - from: 3
        to: 6
        weight: -1.4908101471052364
      - from: 6
        to: 3
        weight: 2.391574724239936
      - from: 4
        to: 5
        weight: -2.879207972256169
      - from: 5
        to: 4
        weight: 2.884901566740267
      - from: 6
        to: 7
        weight: 2.916147957943596
      - from: 7
        to: 6
        weight: 1.0809541939396685
      - from: 6
        to: 8
        weight: -2.149877354307935
      - from: 8
        to: 6
        weight: 2.7150831259875012
      - from: 7
        to: 8
        weight: -1.935178987503773
      - from: 8
        to: 7
        weight: -2.986328980246764
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 420
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
      left:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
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
      - w_yx: -2.9999963016213633
        w_xy: 1.2430356550073773
        w_out: 1.0809497731886542
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9921751194398385
        w_xy: 1.0383010574024567
        w_out: 1.2020984808446475
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9680593918102236
        w_xy: 0.8279121638110728
        w_out: 1.3167008977431434
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9684799197216183
        w_xy: 1.6207652072822833
        w_out: 0.8291659323968807
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9310620866769868
        w_xy: 1.7926576017743105
        w_out: 0.7003902290720206
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9666736292553666
        w_xy: 1.6311191170432382
        w_out: 0.8216845094618478
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9257112406239916
        w_xy: 1.8123545879202014
        w_out: 0.6849798392113066
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9999516574973875
        w_xy: 1.2542381527244253
        w_out: 1.0740300988945801
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9938527093054605
        w_xy: 1.0613836527524052
        w_out: 1.1889292981040012
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -2.9646772156885546
      - from: 1
        to: 0
        weight: -2.9248650191784686
      - from: 0
        to: 2
        weight: -2.8609616518957224
      - from: 2
        to: 0
        weight: -2.7011774122679313
      - from: 0
        to: 3
        weight: 0.9590268772508719
      - from: 3
        to: 0
        weight: 1.3641244983029828
      - from: 0
        to: 5
        weight: -2.863782466064957
      - from: 5
        to: 0
        weight: -2.697065088026412
      - from: 0
        to: 7
        weight: 0.07335920764399445
      - from: 7
        to: 0
        weight: 0.0516222925412326
      - from: 1
        to: 2
        weight: -2.990454352452967
      - from: 2
        to: 1
        weight: -2.8676979628061594
      - from: 3
        to: 4
        weight: 0.08948916541559584
      - from: 4
        to: 3
        weight: 1.1397704352197624
      - from: 3
        to: 5
        weight: 0.5015510681441527
      - from: 5
        to: 3
        weight: -0.37791926342933785
      - from: 3
        to: 7
        weight: 2.6400061539065485
      - from: 7
        to: 3
        weight: 2.82407192002937
      - from: 5
        to: 6
        weight: -2.9999878839698013
      - from: 6
        to: 5
        weight: -2.791476865064364
      - from: 5
        to: 7
        weight: 1.375085983364977
      - from: 7
        to: 5
        weight: 0.9473449400868877
      - from: 7
        to: 8
        weight: 0.5388546032109498
      - from: 8
        to: 7
        weight: 0.7100459986037859
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 428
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
      - w_yx: -0.4592105231555252
        w_xy: 1.8118812729200409
        w_out: 1.8412894516505598
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.737391589378925
        w_xy: -2.991953884997315
        w_out: -0.34651660043044014
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.5191072121406646
        w_xy: 1.4434035586146454
        w_out: -1.4642748730126993
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.0034298978140523293
        w_xy: 1.4215119962695877
        w_out: 1.9396667513124923
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.5153754386050577
        w_xy: -2.990027142121226
        w_out: -0.6461078389138202
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.161630081122473
        w_xy: -2.890170157912867
        w_out: -0.9917070792965501
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.9107776108640648
        w_xy: -0.5834111962305297
        w_out: 1.8068445541277802
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.450670900286596
        w_xy: 2.9784220031873874
        w_out: 0.7183880770966218
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.5400678430223786
        w_xy: 0.13286921231622703
        w_out: -1.915514174862894
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 1.572384799241108
      - from: 1
        to: 0
        weight: -2.04765658183621
      - from: 0
        to: 2
        weight: -2.4397369843956644
      - from: 2
        to: 0
        weight: -2.9263953405258407
      - from: 0
        to: 5
        weight: -2.901802826435936
      - from: 5
        to: 0
        weight: -2.29124556775151
      - from: 1
        to: 2
        weight: -2.9991707145429083
      - from: 2
        to: 1
        weight: 2.9536324530672
      - from: 1
        to: 3
        weight: 2.7920681661726086
      - from: 3
        to: 1
        weight: 2.1461594127606367
      - from: 2
        to: 3
        weight: 1.690752036921504
      - from: 3
        to: 2
        weight: -1.165934032180513
      - from: 2
        to: 4
        weight: -0.5980695792441786
      - from: 4
        to: 2
        weight: 0.5913459209986541
      - from: 3
        to: 4
        weight: 1.1596104568546781
      - from: 4
        to: 3
        weight: -1.685081026335998
      - from: 5
        to: 6
        weight: -0.7866084890955714
      - from: 6
        to: 5
        weight: -1.1110498174779482
      - from: 5
        to: 7
        weight: -2.917121745840826
      - from: 7
        to: 5
        weight: -0.13739442547420289
      - from: 6
        to: 7
        weight: 2.946240484944619
      - from: 7
        to: 6
        weight: -2.6946613055436996
      - from: 6
        to: 8
        weight: 0.9189148721024873
      - from: 8
        to: 6
        weight: 2.9986597597833873
      - from: 7
        to: 8
        weight: 0.3409345611716418
      - from: 8
        to: 7
        weight: 1.5186676934127645
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 439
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
      back:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
      right:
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
      - w_yx: 2.140181450132287
        w_xy: -2.9478186228704706
        w_out: -0.9264422260172347
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 0.5102450293713712
        w_xy: 1.2199075284936018
        w_out: 1.9846614806293168
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.7210627424800924
        w_xy: 1.5590320185811342
        w_out: -1.3329677816827823
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.214453003020402
        w_xy: 0.5161248551983211
        w_out: 1.9851493435209173
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.5641275872945308
        w_xy: -2.7235703073205637
        w_out: -1.329999077232434
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9951121020886955
        w_xy: 2.5844855355890397
        w_out: -0.47103056071575716
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.6237737596538593
        w_xy: 2.7523388970232068
        w_out: 1.2945793400334833
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.7326063543745902
        w_xy: -0.07806706171035588
        w_out: 1.897925351964631
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.919246272161349
        w_xy: -2.810709762582279
        w_out: 0.12450244854092711
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: -0.06963975387291581
      - from: 1
        to: 0
        weight: -1.8075056874794122
      - from: 0
        to: 2
        weight: -2.2354506282272024
      - from: 2
        to: 0
        weight: 1.4354717767080054
      - from: 0
        to: 3
        weight: 1.9604423888351405
      - from: 3
        to: 0
        weight: 2.65949743786009
      - from: 0
        to: 6
        weight: 0.0833078415890939
      - from: 6
        to: 0
        weight: -2.9194132955441754
      - from: 1
        to: 2
        weight: 2.5055355033793227
      - from: 2
        to: 1
        weight: -0.9397398007193538
      - from: 3
        to: 4
        weight: -1.1703693275859703
      - from: 4
        to: 3
        weight: -0.7975403386034859
      - from: 3
        to: 5
        weight: -2.815551767816272
      - from: 5
        to: 3
        weight: 0.36326136048991164
      - from: 3
        to: 6
        weight: 0.9527144245111001
      - from: 6
        to: 3
        weight: -0.5016748667062011
      - from: 4
        to: 5
        weight: 2.9373116816938665
      - from: 5
        to: 4
        weight: -1.9238272182068141
      - from: 6
        to: 7
        weight: 2.543950133616427
      - from: 7
        to: 6
        weight: -2.4719315436462312
      - from: 6
        to: 8
        weight: 1.556081695935282
      - from: 8
        to: 6
        weight: -2.9366080290070737
      - from: 7
        to: 8
        weight: 2.4258285567245452
      - from: 8
        to: 7
        weight: 0.652475950964048
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 456
  body:
    core:
      front:
        type: hinge
        attachment:
          type: hinge
      left:
        type: hinge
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
      - w_yx: 2.9272758526278984
        w_xy: -1.8149533492521597
        w_out: -1.0806825360516676
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -0.29267350204239617
        w_xy: 2.1481517379502986
        w_out: -1.8026992346951398
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.1446648806656867
        w_xy: -0.9121377658755779
        w_out: 1.9982969808452733
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.679471697798299
        w_xy: 1.1790288753499016
        w_out: 1.4577627887982398
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -1.6675903821012614
        w_xy: 2.8823522101810575
        w_out: -1.180207978427084
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.2705361884403716
        w_xy: -0.47220291744643217
        w_out: -1.7471797559303168
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.6438806434590214
        w_xy: -2.9352069078887304
        w_out: 0.2830395009602777
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9119831370707825
        w_xy: -1.761490425075995
        w_out: -1.1177669946748345
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 1.6763790532094602
        w_xy: 0.3218346006650063
        w_out: -1.9413745496369565
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 2.943022658515423
      - from: 1
        to: 0
        weight: -1.4738314647305422
      - from: 0
        to: 2
        weight: -2.797588213830342
      - from: 2
        to: 0
        weight: -0.5918857159547919
      - from: 0
        to: 3
        weight: 1.486672731791647
      - from: 3
        to: 0
        weight: -2.8021516048085147
      - from: 0
        to: 6
        weight: 0.2146148433367715
      - from: 6
        to: 0
        weight: 1.0094161193650224
      - from: 2
        to: 3
        weight: -2.5723332608197462
      - from: 3
        to: 2
        weight: 1.7321375885337171
      - from: 2
        to: 6
        weight: 2.996316117444615
      - from: 6
        to: 2
        weight: -2.410665418190008
      - from: 3
        to: 4
        weight: -1.9060804614408857
      - from: 4
        to: 3
        weight: -0.5180672757708731
      - from: 3
        to: 5
        weight: -0.8078032618209285
      - from: 5
        to: 3
        weight: 2.97865476895832
      - from: 3
        to: 6
        weight: 1.4756222543626785
      - from: 6
        to: 3
        weight: -1.4079490756860342
      - from: 4
        to: 5
        weight: -2.532877477110927
      - from: 5
        to: 4
        weight: 2.8691113944632294
      - from: 6
        to: 7
        weight: -2.612775483427707
      - from: 7
        to: 6
        weight: -2.1681178361622653
      - from: 6
        to: 8
        weight: 0.15342365586359313
      - from: 8
        to: 6
        weight: 1.5342341016837273
      - from: 7
        to: 8
        weight: -0.9495258345432978
      - from: 8
        to: 7
        weight: -2.9988197350952337
    steering: 1.0
  target:
  - 5.0
  - 0.0
- name: individual 458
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
      left:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
      back:
        type: hinge
        attachment:
          type: hinge
      right:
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
      - w_yx: -1.6255257085222579
        w_xy: -2.4097285623123224
        w_out: 1.9676708117507118
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.9192181205523084
        w_xy: 0.49908918668360214
        w_out: -1.6668351143709128
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.583875609550408
        w_xy: 1.6900609686265562
        w_out: 0.4358419227191751
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.8120235653333925
        w_xy: -1.2269151563027672
        w_out: -0.7729306112016328
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.358732380361006
        w_xy: -1.6955109530042847
        w_out: 1.9769302590064255
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.4550459814987216
        w_xy: -1.881041912674768
        w_out: -0.2798958817079558
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.9648108012791745
        w_xy: -0.26325682102434594
        w_out: 1.5740704333485456
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: -2.211797271715148
        w_xy: -1.8778109641656278
        w_out: 1.9941748938595691
        bias_x: 0.0
        bias_y: 0.0
      - w_yx: 2.8830132440566785
        w_xy: -1.0163803941164824
        w_out: -0.9102075677433641
        bias_x: 0.0
        bias_y: 0.0
      couplings:
      - from: 0
        to: 1
        weight: 1.9003565411865433
      - from: 1
        to: 0
        weight: -2.8222415629050377
      - from: 0
        to: 2
        weight: -2.150784620225692
      - from: 2
        to: 0
        weight: -2.8604300499100113
      - from: 0
        to: 3
        weight: 0.7832855775474263
      - from: 3
        to: 0
        weight: -2.361957239954964
      - from: 0
        to: 5
        weight: -1.0170403935155288
      - from: 5
        to: 0
        weight: 2.004568986540704
      - from: 0
        to: 7
        weight: 1.8259036286931196
      - from: 7
        to: 0
        weight: 2.0389882391632175
      - from: 1
        to: 2
        weight: -2.9787085754446725
      - from: 2
        to: 1
        weight: 2.739743551638889
      - from: 3
        to: 4
        weight: 2.9613051130268992
      - from: 4
        to: 3
        weight: -2.6733470964976203
      - from: 3
        to: 5
        weight: -2.717328190785026
      - from: 5
        to: 3
        weight: -2.5875821239901393
      - from: 3
        to: 7
        weight: 2.2031080187287353
      - from: 7
        to: 3
        weight: -1.274648055647541
      - from: 5
        to: 6
        weight: -2.6343497224199117
      - from: 6
        to: 5
        weight: 2.9976080576969912
      - from: 5
        to: 7
        weight: -1.8157057368600737
      - from: 7
        to: 5
        weight: 1.4920558938805004
      - from: 7
        to: 8
        weight: -2.562748133185659
      - from: 8
        to: 7
        weight: 2.989145174350297
    steering: 1.0
  target:
  - 5.0
  - 0.0
