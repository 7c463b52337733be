seed: 106
trials:
- name: cube-back-0
  object:
    shape: cube
    mass: 0.49208353495850105
    friction: 0.5404001528936572
  sensor_noise: 0.6841800347464038
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.85776917841233
    onset: 0.5
    duration: 1.3757187974974099
    rise: 0.4785592778764792
    off_axis_deg: 6.5121036260232685
    tremor: 0.015336619583120993
  label: back
  faults: []
- name: cube-back-1
  object:
    shape: cube
    mass: 0.19473949633943616
    friction: 0.555247746346552
  sensor_noise: 1.4538722715688197
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.900401571950262
    onset: 0.5
    duration: 1.1470243553170636
    rise: 0.2411484263706681
    off_axis_deg: 5.903822096377054
    tremor: 0.004143363715158674
  label: back
  faults: []
- name: cube-back-2
  object:
    shape: cube
    mass: 0.37087759329953474
    friction: 0.8992837663573862
  sensor_noise: 1.277944232837136
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.1749767735745005
    onset: 0.5
    duration: 1.5968494413343552
    rise: 0.61454340007651
    off_axis_deg: 8.378653289351801
    tremor: 0.007435411671375966
  label: back
  faults: []
- name: cube-back-3
  object:
    shape: cube
    mass: 0.08708532381865439
    friction: 0.5045039534735033
  sensor_noise: 1.5461529536977432
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.542722638588916
    onset: 0.5
    duration: 1.3540894507132393
    rise: 0.45546184066397244
    off_axis_deg: 7.819508877538248
    tremor: 0.07841640556523603
  label: back
  faults: []
- name: cube-back-4
  object:
    shape: cube
    mass: 0.13806433201558022
    friction: 0.8236939579477408
  sensor_noise: 1.9904893470712877
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.538608507349727
    onset: 0.5
    duration: 1.707480804084253
    rise: 0.7333064186006955
    off_axis_deg: 18.06778183068663
    tremor: 0.02158734877301356
  label: back
  faults: []
- name: cube-back-5
  object:
    shape: cube
    mass: 0.2926485522325462
    friction: 1.1832934262737371
  sensor_noise: 1.641985894916313
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.465571910409683
    onset: 0.5
    duration: 1.1661157257535744
    rise: 0.29318370009937506
    off_axis_deg: 14.069844307946378
    tremor: 0.06469462777192571
  label: back
  faults: []
- name: cube-back-6
  object:
    shape: cube
    mass: 0.0593230029348996
    friction: 0.8700240461109346
  sensor_noise: 1.2095159846147032
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.007661146000531
    onset: 0.5
    duration: 2.003457313217788
    rise: 0.595175946266839
    off_axis_deg: 19.814271436974536
    tremor: 0.009351741043378744
  label: back
  faults: []
- name: cube-back-7
  object:
    shape: cube
    mass: 0.48514321871924443
    friction: 0.8722776173846774
  sensor_noise: 1.353910791966873
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6762182135307095
    onset: 0.5
    duration: 1.3945222306900744
    rise: 0.4413095031439751
    off_axis_deg: 15.588726395185315
    tremor: 0.029976259448047493
  label: back
  faults: []
- name: cube-back-8
  object:
    shape: cube
    mass: 0.2927184808065686
    friction: 1.4753343812154642
  sensor_noise: 0.7004331251308757
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.7247434504766375
    onset: 0.5
    duration: 1.851986114166427
    rise: 0.49827609053150024
    off_axis_deg: 19.936160557587616
    tremor: 0.05614106369926316
  label: back
  faults: []
- name: cube-back-9
  object:
    shape: cube
    mass: 0.3859197051587483
    friction: 0.9231899595675456
  sensor_noise: 0.9127540005212516
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8889897739215584
    onset: 0.5
    duration: 1.577162705634937
    rise: 0.5548120162283544
    off_axis_deg: 9.111525286101042
    tremor: 0.06270859482756799
  label: back
  faults: []
- name: cube-back-10
  object:
    shape: cube
    mass: 0.48480338817131424
    friction: 1.0243505731943527
  sensor_noise: 1.4191315358085093
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.108658528735394
    onset: 0.5
    duration: 1.752778073416553
    rise: 0.7877071996006739
    off_axis_deg: 8.16183389724252
    tremor: 0.012501142579483987
  label: back
  faults: []
- name: cube-back-11
  object:
    shape: cube
    mass: 0.18966304829159175
    friction: 1.008687233577735
  sensor_noise: 1.8597802673827437
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.36520540534026
    onset: 0.5
    duration: 1.6795231017515815
    rise: 0.36185214738655225
    off_axis_deg: 0.5411975747696451
    tremor: 0.044187673929763596
  label: back
  faults: []
- name: cube-back-12
  object:
    shape: cube
    mass: 0.32836847238582145
    friction: 0.6170078590377047
  sensor_noise: 1.9075970813395182
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.18960555502907
    onset: 0.5
    duration: 1.676734822836626
    rise: 0.2492812208384899
    off_axis_deg: 14.062782934862074
    tremor: 0.06943662849294757
  label: back
  faults: []
- name: cube-back-13
  object:
    shape: cube
    mass: 0.2589230672731202
    friction: 1.30109275669226
  sensor_noise: 1.0154895581935879
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.285685939106286
    onset: 0.5
    duration: 1.7501718108408
    rise: 0.4648989033657338
    off_axis_deg: 4.911978779528521
    tremor: 0.060741261827707886
  label: back
  faults: []
- name: cube-back-14
  object:
    shape: cube
    mass: 0.4670556778378226
    friction: 1.0987544887850453
  sensor_noise: 1.2383687037981128
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6229695370771444
    onset: 0.5
    duration: 1.4126979845688457
    rise: 0.24255442871940286
    off_axis_deg: 19.328979348809344
    tremor: 0.03373362944425944
  label: back
  faults: []
- name: cube-back-15
  object:
    shape: cube
    mass: 0.1857164225025833
    friction: 1.1480046826308024
  sensor_noise: 1.3211642473012566
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.519097789101613
    onset: 0.5
    duration: 1.9907623856303114
    rise: 0.7948382143216044
    off_axis_deg: 0.9670245647834164
    tremor: 0.06540519798381395
  label: back
  faults: []
- name: cube-front-0
  object:
    shape: cube
    mass: 0.328582646078312
    friction: 1.3504731624248953
  sensor_noise: 1.5681543589523599
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.3808109079778466
    onset: 0.5
    duration: 1.5897696584051508
    rise: 0.31748589887860745
    off_axis_deg: 7.401631546663983
    tremor: 0.03616196694388133
  label: front
  faults: []
- name: cube-front-1
  object:
    shape: cube
    mass: 0.42071874205253823
    friction: 1.1839175040690764
  sensor_noise: 0.8207961041696328
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.443288161701455
    onset: 0.5
    duration: 1.490324628158337
    rise: 0.6232634224245399
    off_axis_deg: 7.615517321911103
    tremor: 0.07671724638809037
  label: front
  faults: []
- name: cube-front-2
  object:
    shape: cube
    mass: 0.2334174665744037
    friction: 1.208848646584638
  sensor_noise: 0.542956060165217
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.207652946310531
    onset: 0.5
    duration: 1.1477408350107972
    rise: 0.2900886539238723
    off_axis_deg: 7.438524284298554
    tremor: 0.06139367056884175
  label: front
  faults: []
- name: cube-front-3
  object:
    shape: cube
    mass: 0.1672154607620355
    friction: 0.9111366472133348
  sensor_noise: 0.9893569149599174
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.087516896184422
    onset: 0.5
    duration: 1.5760180776829738
    rise: 0.3109888856519224
    off_axis_deg: 4.360848924681042
    tremor: 0.04867613169321266
  label: front
  faults: []
- name: cube-front-4
  object:
    shape: cube
    mass: 0.3591672640642399
    friction: 0.888161618057484
  sensor_noise: 0.8164172766707861
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6872719284923763
    onset: 0.5
    duration: 1.681658643092102
    rise: 0.6163526978405871
    off_axis_deg: 17.645006179341724
    tremor: 0.0064329226264738535
  label: front
  faults: []
- name: cube-front-5
  object:
    shape: cube
    mass: 0.2589171279601168
    friction: 1.0757153730745244
  sensor_noise: 0.7322017413939451
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6747582529983864
    onset: 0.5
    duration: 1.1582378485029223
    rise: 0.27823937094486967
    off_axis_deg: 16.427252806711046
    tremor: 0.005965222987333912
  label: front
  faults: []
- name: cube-front-6
  object:
    shape: cube
    mass: 0.45158892986611543
    friction: 1.2843642368123431
  sensor_noise: 1.513356368838327
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.9102073693374635
    onset: 0.5
    duration: 1.6799042474748642
    rise: 0.7841843946886391
    off_axis_deg: 7.708056914280452
    tremor: 0.07669514588125469
  label: front
  faults: []
- name: cube-front-7
  object:
    shape: cube
    mass: 0.41015498918345694
    friction: 1.059875008411972
  sensor_noise: 1.092560172466481
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.942084228364507
    onset: 0.5
    duration: 1.6726759725769582
    rise: 0.21741642608102094
    off_axis_deg: 14.913574738060618
    tremor: 0.05754661083172995
  label: front
  faults: []
- name: cube-front-8
  object:
    shape: cube
    mass: 0.39514303243784826
    friction: 0.7171417315524969
  sensor_noise: 0.8061848999529839
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.5605032797527905
    onset: 0.5
    duration: 1.4039816950718733
    rise: 0.26694497354931285
    off_axis_deg: 18.30660804162642
    tremor: 0.0500466229811994
  label: front
  faults: []
- name: cube-front-9
  object:
    shape: cube
    mass: 0.10712704817591816
    friction: 1.4033533163383582
  sensor_noise: 0.8825067606501265
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.7320727971764418
    onset: 0.5
    duration: 1.7177244699657188
    rise: 0.7609972579817812
    off_axis_deg: 14.039178708515198
    tremor: 0.05003366218960329
  label: front
  faults: []
- name: cube-front-10
  object:
    shape: cube
    mass: 0.16117721353196154
    friction: 0.6618091913646348
  sensor_noise: 1.7397972159342114
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.928584976263235
    onset: 0.5
    duration: 1.8933652834187171
    rise: 0.7957069047940084
    off_axis_deg: 7.229160488967823
    tremor: 0.07789078675689821
  label: front
  faults: []
- name: cube-front-11
  object:
    shape: cube
    mass: 0.08824114548454079
    friction: 0.7514789482574439
  sensor_noise: 0.6037975287033672
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.3011361723736918
    onset: 0.5
    duration: 1.3949843527562016
    rise: 0.2963613330297932
    off_axis_deg: 14.737931310804305
    tremor: 0.07094397270187186
  label: front
  faults: []
- name: cube-front-12
  object:
    shape: cube
    mass: 0.3631121262569526
    friction: 0.6503756851869688
  sensor_noise: 1.689227193455056
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.964647953807953
    onset: 0.5
    duration: 1.941641501949476
    rise: 0.5742714581429866
    off_axis_deg: 8.974605716805403
    tremor: 0.07230481313062313
  label: front
  faults: []
- name: cube-front-13
  object:
    shape: cube
    mass: 0.3298633819944
    friction: 1.289710321247831
  sensor_noise: 1.1710293431726064
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.665408953478282
    onset: 0.5
    duration: 1.3671612626598246
    rise: 0.4930328753313801
    off_axis_deg: 1.4174365950020262
    tremor: 0.05697127230250801
  label: front
  faults: []
- name: cube-front-14
  object:
    shape: cube
    mass: 0.2036483495401632
    friction: 0.7520319828294364
  sensor_noise: 0.6370273703469715
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.2564716432545735
    onset: 0.5
    duration: 1.7021555530098116
    rise: 0.31440223205753515
    off_axis_deg: 6.090347289312305
    tremor: 0.016223118663206196
  label: front
  faults: []
- name: cube-front-15
  object:
    shape: cube
    mass: 0.15728606936458933
    friction: 0.5339357829572112
  sensor_noise: 0.610609939351113
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.2990173192137604
    onset: 0.5
    duration: 1.2612564283341916
    rise: 0.3654035135531196
    off_axis_deg: 16.406311521002635
    tremor: 0.0185267730185924
  label: front
  faults: []
- name: cube-up-0
  object:
    shape: cube
    mass: 0.3492498650826612
    friction: 1.1031856117645444
  sensor_noise: 1.5392098502559788
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.586684544282576
    onset: 0.5
    duration: 2.1830207853524923
    rise: 0.7486094800922418
    off_axis_deg: 16.57770052021099
    tremor: 0.0497724235300061
  label: up
  faults: []
- name: cube-up-1
  object:
    shape: cube
    mass: 0.3842498480164067
    friction: 1.177211925687394
  sensor_noise: 1.445903293266428
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.640438209211398
    onset: 0.5
    duration: 1.904266650567187
    rise: 0.5530770791917177
    off_axis_deg: 9.712112323919811
    tremor: 0.021856774800269277
  label: up
  faults: []
- name: cube-up-2
  object:
    shape: cube
    mass: 0.4614210703050315
    friction: 0.5959306239894955
  sensor_noise: 1.2737479891772443
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.296396955857205
    onset: 0.5
    duration: 1.45022293943128
    rise: 0.3388021610135139
    off_axis_deg: 18.507603462293655
    tremor: 0.06763438752091636
  label: up
  faults: []
- name: cube-up-3
  object:
    shape: cube
    mass: 0.09175920937794273
    friction: 0.5279454126680931
  sensor_noise: 1.4895393413720042
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.219067932028362
    onset: 0.5
    duration: 1.9028513362230222
    rise: 0.5654707330748048
    off_axis_deg: 5.318638319060187
    tremor: 0.03690967260378031
  label: up
  faults: []
- name: cube-up-4
  object:
    shape: cube
    mass: 0.3292018532833745
    friction: 1.2507058876909052
  sensor_noise: 1.087212655780518
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.779786460634666
    onset: 0.5
    duration: 2.0398748775681987
    rise: 0.564011679920136
    off_axis_deg: 13.38564470795401
    tremor: 0.007846073817878923
  label: up
  faults: []
- name: cube-up-5
  object:
    shape: cube
    mass: 0.47169534681960423
    friction: 1.208068611313383
  sensor_noise: 0.6417748562936594
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.1943570998095505
    onset: 0.5
    duration: 1.50778094559937
    rise: 0.49610506695004924
    off_axis_deg: 5.3617953080843535
    tremor: 0.02715645649027027
  label: up
  faults: []
- name: cube-up-6
  object:
    shape: cube
    mass: 0.4191536521159937
    friction: 0.8396230772608916
  sensor_noise: 1.388156505738962
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.361227427596904
    onset: 0.5
    duration: 1.4010444640966833
    rise: 0.42092214128523153
    off_axis_deg: 5.192734065892822
    tremor: 0.010857106778222665
  label: up
  faults: []
- name: cube-up-7
  object:
    shape: cube
    mass: 0.2845915815312962
    friction: 1.0107554128807723
  sensor_noise: 1.2009571221589501
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.3900559539483268
    onset: 0.5
    duration: 1.9718073088146948
    rise: 0.649439729193066
    off_axis_deg: 9.931032373680912
    tremor: 0.036905559146217945
  label: up
  faults: []
- name: cube-up-8
  object:
    shape: cube
    mass: 0.22379104619486884
    friction: 1.181458219903139
  sensor_noise: 1.065780371850141
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.2343188005704802
    onset: 0.5
    duration: 1.6447437710096313
    rise: 0.4868677433687264
    off_axis_deg: 9.578552652381532
    tremor: 0.06761006516133072
  label: up
  faults: []
- name: cube-up-9
  object:
    shape: cube
    mass: 0.27476497566715236
    friction: 0.7891849742394076
  sensor_noise: 1.4665665912148982
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.287249780960705
    onset: 0.5
    duration: 2.188982298211429
    rise: 0.7609612818777562
    off_axis_deg: 4.24995077018588
    tremor: 0.0567683912374844
  label: up
  faults: []
- name: cube-up-10
  object:
    shape: cube
    mass: 0.4335607696260004
    friction: 1.1944809643204
  sensor_noise: 1.632549216050958
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.768233849297705
    onset: 0.5
    duration: 1.945717889103677
    rise: 0.7481292813662559
    off_axis_deg: 2.8865625880883794
    tremor: 0.001697655980420416
  label: up
  faults: []
- name: cube-up-11
  object:
    shape: cube
    mass: 0.15821123276379218
    friction: 0.765037618172939
  sensor_noise: 0.8616652174986561
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.1511136159044306
    onset: 0.5
    duration: 1.7984591820390232
    rise: 0.336740275118418
    off_axis_deg: 11.09100477103021
    tremor: 0.024241113086515897
  label: up
  faults: []
- name: cube-up-12
  object:
    shape: cube
    mass: 0.41733948459394876
    friction: 0.6138435830386777
  sensor_noise: 0.5262506915665791
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.0586692071989514
    onset: 0.5
    duration: 1.166586728983784
    rise: 0.2571651711926108
    off_axis_deg: 10.993083589521305
    tremor: 0.011212082688952494
  label: up
  faults: []
- name: cube-up-13
  object:
    shape: cube
    mass: 0.34872656975409266
    friction: 1.3664074842261984
  sensor_noise: 1.323044000255176
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.938766722008532
    onset: 0.5
    duration: 1.6084220785874312
    rise: 0.2004533798838493
    off_axis_deg: 5.0400374921031705
    tremor: 0.012755292282789564
  label: up
  faults: []
- name: cube-up-14
  object:
    shape: cube
    mass: 0.22573143991391675
    friction: 0.9222658312096271
  sensor_noise: 0.6726461641269337
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.95297626554033
    onset: 0.5
    duration: 1.7590272183381406
    rise: 0.7038323163833327
    off_axis_deg: 8.606857559506489
    tremor: 0.03672348074999326
  label: up
  faults: []
- name: cube-up-15
  object:
    shape: cube
    mass: 0.3184015360696722
    friction: 0.5107658920449952
  sensor_noise: 1.2710964290253375
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.924377794611138
    onset: 0.5
    duration: 1.5219155369204975
    rise: 0.27827220737784303
    off_axis_deg: 9.439113366966243
    tremor: 0.055352428062164075
  label: up
  faults: []
- name: cube-down-0
  object:
    shape: cube
    mass: 0.35325723599131953
    friction: 1.0244513793235581
  sensor_noise: 0.6543255466405107
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1388099038044088
    onset: 0.5
    duration: 1.7777442064808149
    rise: 0.5939083230473623
    off_axis_deg: 14.66981334582044
    tremor: 0.02053120578646393
  label: down
  faults: []
- name: cube-down-1
  object:
    shape: cube
    mass: 0.18552871805523702
    friction: 0.6865365667615355
  sensor_noise: 1.607589871341863
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.5219267710266697
    onset: 0.5
    duration: 1.6234760041190865
    rise: 0.4969329936735472
    off_axis_deg: 8.947921587050196
    tremor: 0.0752636588322189
  label: down
  faults: []
- name: cube-down-2
  object:
    shape: cube
    mass: 0.42260489385484457
    friction: 0.816366126751715
  sensor_noise: 1.8947773571523387
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0450179318859574
    onset: 0.5
    duration: 1.6834833903044695
    rise: 0.7114129077195925
    off_axis_deg: 19.281490599269368
    tremor: 0.055646656129289214
  label: down
  faults: []
- name: cube-down-3
  object:
    shape: cube
    mass: 0.42805052546762806
    friction: 1.464320386634817
  sensor_noise: 0.6524136410058637
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.0153218863021114
    onset: 0.5
    duration: 2.2312398738585792
    rise: 0.7534152030709209
    off_axis_deg: 2.7870310432051792
    tremor: 0.018226405954444722
  label: down
  faults: []
- name: cube-down-4
  object:
    shape: cube
    mass: 0.3915061866347198
    friction: 1.004738701250825
  sensor_noise: 0.5925882010882049
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.435128623955039
    onset: 0.5
    duration: 1.1872143867149048
    rise: 0.2441085420798938
    off_axis_deg: 6.793924391631563
    tremor: 0.03966303838066471
  label: down
  faults: []
- name: cube-down-5
  object:
    shape: cube
    mass: 0.09811562122446608
    friction: 1.3509112733439461
  sensor_noise: 1.5827441252927394
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.703660931643061
    onset: 0.5
    duration: 1.2425607645469328
    rise: 0.3350958539493767
    off_axis_deg: 19.76659816653116
    tremor: 0.07629520092547726
  label: down
  faults: []
- name: cube-down-6
  object:
    shape: cube
    mass: 0.44899857799918225
    friction: 0.8070123773670348
  sensor_noise: 0.9410910419637788
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.4823509458059347
    onset: 0.5
    duration: 1.762437735172795
    rise: 0.3135532654182641
    off_axis_deg: 16.048457183999624
    tremor: 0.031590680453684516
  label: down
  faults: []
- name: cube-down-7
  object:
    shape: cube
    mass: 0.20421588673987734
    friction: 1.2231083024440599
  sensor_noise: 0.7781233688197506
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.657710085588449
    onset: 0.5
    duration: 1.3398055712136387
    rise: 0.5030852337937024
    off_axis_deg: 12.926609058118984
    tremor: 0.059374947561707886
  label: down
  faults: []
- name: cube-down-8
  object:
    shape: cube
    mass: 0.3315718489619508
    friction: 1.035546469941118
  sensor_noise: 1.956563869707785
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0721058995190829
    onset: 0.5
    duration: 1.8537757529729824
    rise: 0.6588447543087268
    off_axis_deg: 19.09854244904192
    tremor: 0.03191378428845955
  label: down
  faults: []
- name: cube-down-9
  object:
    shape: cube
    mass: 0.25107502226631573
    friction: 1.2812115153647274
  sensor_noise: 1.7054248850904834
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.47117770247339
    onset: 0.5
    duration: 1.3871572205372231
    rise: 0.38285809744371346
    off_axis_deg: 14.333165786638029
    tremor: 0.030576835748847477
  label: down
  faults: []
- name: cube-down-10
  object:
    shape: cube
    mass: 0.3350921148865138
    friction: 1.0454424075644657
  sensor_noise: 0.9348090092241064
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.094512159182284
    onset: 0.5
    duration: 1.3288317383517196
    rise: 0.41399222930855406
    off_axis_deg: 0.816599062820329
    tremor: 0.010630425776885603
  label: down
  faults: []
- name: cube-down-11
  object:
    shape: cube
    mass: 0.05599410051572849
    friction: 0.5404301644844145
  sensor_noise: 1.9511642325819134
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.13088991874991
    onset: 0.5
    duration: 1.9063835831638856
    rise: 0.5461122478641052
    off_axis_deg: 0.8541274394334986
    tremor: 0.0731102269548942
  label: down
  faults: []
- name: cube-down-12
  object:
    shape: cube
    mass: 0.2823280775341292
    friction: 0.5026376877114987
  sensor_noise: 0.5332174091249393
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.58732485472526
    onset: 0.5
    duration: 1.757922575121066
    rise: 0.33548475248406506
    off_axis_deg: 1.0787802035297345
    tremor: 0.015709173938253603
  label: down
  faults: []
- name: cube-down-13
  object:
    shape: cube
    mass: 0.2929008215259744
    friction: 0.992823252753953
  sensor_noise: 1.3463506436029402
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.32515170724188
    onset: 0.5
    duration: 1.6940643738830012
    rise: 0.6834978629497463
    off_axis_deg: 3.4848062793175827
    tremor: 0.021957463600409604
  label: down
  faults: []
- name: cube-down-14
  object:
    shape: cube
    mass: 0.3917745680394121
    friction: 0.858415011862273
  sensor_noise: 1.7242988683387208
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.201794532697595
    onset: 0.5
    duration: 1.5968612748518416
    rise: 0.2514429694503102
    off_axis_deg: 2.4648653904454454
    tremor: 0.02027291063858292
  label: down
  faults: []
- name: cube-down-15
  object:
    shape: cube
    mass: 0.11745135080751767
    friction: 1.2419330282107282
  sensor_noise: 1.4866711015511656
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.7252035068445344
    onset: 0.5
    duration: 1.7321599902431213
    rise: 0.5200758614782155
    off_axis_deg: 18.89124694983887
    tremor: 0.012818921457486745
  label: down
  faults: []
- name: cube-joint_grasp-0
  object:
    shape: cube
    mass: 0.37541469287498896
    friction: 1.4065973978005815
  sensor_noise: 1.3032297784935465
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.38943441369052334
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03252011380086994
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-1
  object:
    shape: cube
    mass: 0.25450930065397737
    friction: 1.0239491614606357
  sensor_noise: 1.4117820304524336
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2239264351125216
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.029091024293936084
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-2
  object:
    shape: cube
    mass: 0.33640792797523517
    friction: 1.3824323277246835
  sensor_noise: 1.1370021918647886
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4707694010910588
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09016003013275539
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-3
  object:
    shape: cube
    mass: 0.29350173978114374
    friction: 0.5469086515143011
  sensor_noise: 0.5392234290462101
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.25193912678590147
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.025120273236906413
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-4
  object:
    shape: cube
    mass: 0.22001155972188324
    friction: 0.9259888489945057
  sensor_noise: 1.288990752965767
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24332540098161415
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05610629667114887
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-5
  object:
    shape: cube
    mass: 0.07585123660154465
    friction: 1.0963710171070402
  sensor_noise: 1.9046436052567564
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.36635501458899533
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.042343059398380914
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-6
  object:
    shape: cube
    mass: 0.17009371036166113
    friction: 1.266351531484355
  sensor_noise: 0.7598476901224227
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24531237356448532
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06965866072305126
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-7
  object:
    shape: cube
    mass: 0.2403149525310695
    friction: 0.580687062636916
  sensor_noise: 1.0309185555111902
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.10874095447043289
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08787671566355587
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-8
  object:
    shape: cube
    mass: 0.22399733186520904
    friction: 1.2760076608818083
  sensor_noise: 1.1948923188455016
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.21139149454451667
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06230694697814795
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-9
  object:
    shape: cube
    mass: 0.10588191764532226
    friction: 0.5079292218429272
  sensor_noise: 1.2292856255937874
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.16303163342141938
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.035045847732803614
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-10
  object:
    shape: cube
    mass: 0.1876695749958353
    friction: 1.4162789502054172
  sensor_noise: 0.7967437478147514
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4555548917466682
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08826385601464924
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-11
  object:
    shape: cube
    mass: 0.14388740325453253
    friction: 1.3114622880885878
  sensor_noise: 0.5721402827600965
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.13350229676561606
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05469612492935577
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-12
  object:
    shape: cube
    mass: 0.16790164338921
    friction: 0.7507248805500154
  sensor_noise: 1.9319472251115368
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17999915110810805
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0773287271671119
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-13
  object:
    shape: cube
    mass: 0.35803270999894904
    friction: 0.9079305539120539
  sensor_noise: 1.688398666844754
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.30617007488708203
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.027463177917132164
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-14
  object:
    shape: cube
    mass: 0.2435599061266362
    friction: 0.7145035154253414
  sensor_noise: 0.5412750424596966
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24064179554668735
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0972786053695574
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-15
  object:
    shape: cube
    mass: 0.43019199991895213
    friction: 0.7757694888828311
  sensor_noise: 0.7063236743859003
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3825529508779031
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.029695882348050952
  label: joint_grasp
  faults: []
- name: cube-twist-0
  object:
    shape: cube
    mass: 0.42390123611696173
    friction: 1.2455389730925006
  sensor_noise: 0.6465385427434307
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03914211811982997
    onset: 0.5
    duration: 1.5037241781053023
    rise: 0.4377655251302801
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-1
  object:
    shape: cube
    mass: 0.4166137423326282
    friction: 1.3381731994952
  sensor_noise: 0.8909550545754601
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.023863343126346047
    onset: 0.5
    duration: 1.265133587586715
    rise: 0.3077176351130659
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-2
  object:
    shape: cube
    mass: 0.1179724786143061
    friction: 0.917791479940197
  sensor_noise: 1.1321319897955968
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.019536312436285442
    onset: 0.5
    duration: 1.1185661596055394
    rise: 0.4395930583899541
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-3
  object:
    shape: cube
    mass: 0.43486645937620677
    friction: 1.0588448038118337
  sensor_noise: 1.3021670800720004
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03891048686235577
    onset: 0.5
    duration: 1.7533136536209368
    rise: 0.5971767328830975
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-4
  object:
    shape: cube
    mass: 0.13896191480199319
    friction: 1.251091389186631
  sensor_noise: 1.6291576861330717
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03879612650783347
    onset: 0.5
    duration: 1.3295575568651183
    rise: 0.38428126183062633
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-5
  object:
    shape: cube
    mass: 0.43706353841377443
    friction: 1.3830739778989898
  sensor_noise: 1.8712946072755028
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.015591494284945995
    onset: 0.5
    duration: 1.4934481100518522
    rise: 0.46038508318990995
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-6
  object:
    shape: cube
    mass: 0.4825942291622541
    friction: 1.0574700921667282
  sensor_noise: 1.278667977617648
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.0197706138256159
    onset: 0.5
    duration: 1.546808665553181
    rise: 0.4966775193798163
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-7
  object:
    shape: cube
    mass: 0.09679735143132193
    friction: 1.4752740515162324
  sensor_noise: 0.8126152055653608
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03666656819668394
    onset: 0.5
    duration: 1.5967844076064501
    rise: 0.5946858870381289
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-8
  object:
    shape: cube
    mass: 0.25132241042779624
    friction: 0.6911689626895018
  sensor_noise: 1.8745836848032598
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.01776291708041252
    onset: 0.5
    duration: 1.6436628196421001
    rise: 0.4834526567256106
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-9
  object:
    shape: cube
    mass: 0.055741404115562054
    friction: 0.9818867270969396
  sensor_noise: 1.9946892550966853
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03496115850459572
    onset: 0.5
    duration: 1.6510344100369503
    rise: 0.5532131498087663
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-10
  object:
    shape: cube
    mass: 0.277724066231503
    friction: 1.1397070012417196
  sensor_noise: 1.466737943338704
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.030117399809711558
    onset: 0.5
    duration: 1.7711771177855942
    rise: 0.5817757179387675
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-11
  object:
    shape: cube
    mass: 0.3317115937947229
    friction: 0.7267018942671527
  sensor_noise: 1.1373544557519897
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.035782680249711624
    onset: 0.5
    duration: 1.2723191342680225
    rise: 0.2712389119874029
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-12
  object:
    shape: cube
    mass: 0.13327810913470445
    friction: 0.511807028655884
  sensor_noise: 0.8518362240276593
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03265008060248393
    onset: 0.5
    duration: 0.9699461227049501
    rise: 0.2566722113497113
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-13
  object:
    shape: cube
    mass: 0.3997093818522519
    friction: 0.8948468122411793
  sensor_noise: 0.8964434665356871
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.017879721080243504
    onset: 0.5
    duration: 1.50026584826246
    rise: 0.3166731495585816
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-14
  object:
    shape: cube
    mass: 0.49127533835702397
    friction: 0.9500514393736881
  sensor_noise: 1.9261451453993907
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.025723662408421874
    onset: 0.5
    duration: 1.4270121626005858
    rise: 0.3896107786723271
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-15
  object:
    shape: cube
    mass: 0.4180537263920329
    friction: 0.6443746850776468
  sensor_noise: 1.2308839612158575
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.022929204786125732
    onset: 0.5
    duration: 1.3277676910098264
    rise: 0.5710538588103696
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-bump-0
  object:
    shape: cube
    mass: 0.4818944508129025
    friction: 1.139367411350091
  sensor_noise: 1.3590636550936757
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.399949049419632
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-1
  object:
    shape: cube
    mass: 0.45826055160774604
    friction: 1.0922296001687857
  sensor_noise: 1.5768894904684767
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.682949949458358
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-2
  object:
    shape: cube
    mass: 0.44816975154909156
    friction: 0.5763306135459921
  sensor_noise: 1.408896832852412
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.238197703869873
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-3
  object:
    shape: cube
    mass: 0.47254131851950476
    friction: 1.083475957453141
  sensor_noise: 1.6663532259238893
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.349700404797678
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-4
  object:
    shape: cube
    mass: 0.189651566341152
    friction: 0.7450804157075106
  sensor_noise: 1.7679279853272227
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.904199316184803
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-5
  object:
    shape: cube
    mass: 0.05629057776784241
    friction: 0.8164187235450008
  sensor_noise: 1.023008612430821
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.752608550464409
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-6
  object:
    shape: cube
    mass: 0.09110176422654453
    friction: 1.2849190656529408
  sensor_noise: 0.5610450733895767
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.016651859912633
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-7
  object:
    shape: cube
    mass: 0.4321646133263166
    friction: 0.9315061805556509
  sensor_noise: 1.1367947961941742
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 9.270159430012274
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-8
  object:
    shape: cube
    mass: 0.3089856585427505
    friction: 0.5140431230466523
  sensor_noise: 0.533047182250979
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.930876522912184
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-9
  object:
    shape: cube
    mass: 0.08575588359688954
    friction: 1.4850812084185647
  sensor_noise: 1.9691514659132667
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.845741045595843
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-10
  object:
    shape: cube
    mass: 0.13849627341911347
    friction: 0.8481603769691346
  sensor_noise: 1.0318874303530168
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 3.57422432282847
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-11
  object:
    shape: cube
    mass: 0.3431497548878392
    friction: 1.1666868234951235
  sensor_noise: 1.5718732172314025
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.291072699256519
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-12
  object:
    shape: cube
    mass: 0.15756623402132985
    friction: 0.5128035963111326
  sensor_noise: 1.6299233587036617
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.654275516219911
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-13
  object:
    shape: cube
    mass: 0.4775090713676201
    friction: 0.6900288798487074
  sensor_noise: 1.3503839738176941
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 3.013564900811236
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-14
  object:
    shape: cube
    mass: 0.08037961192815728
    friction: 1.1945540040262197
  sensor_noise: 1.4933354927518712
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.857595126667146
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-15
  object:
    shape: cube
    mass: 0.3718717279953422
    friction: 1.0086654684851388
  sensor_noise: 0.8086991675017206
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 5.668396915516989
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-insist-0
  object:
    shape: cube
    mass: 0.05839513782747218
    friction: 0.9692914957093774
  sensor_noise: 0.8510389539888965
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.578869982042546
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.031807835717961
    tremor: 0.02163871795949433
    rate: 5.329345677511939
  label: back
  faults: []
- name: cube-insist-1
  object:
    shape: cube
    mass: 0.15937801594116918
    friction: 0.9990379851537808
  sensor_noise: 0.7222852142441335
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.305573303519989
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.4870464301058406
    tremor: 0.041446606245516555
    rate: 6.976357293398367
  label: back
  faults: []
- name: cube-insist-2
  object:
    shape: cube
    mass: 0.45148843419101586
    friction: 1.1888782970502565
  sensor_noise: 1.4715425461707428
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.662397561457556
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.707136096377022
    tremor: 0.06048812169493838
    rate: 2.8847899455620416
  label: back
  faults: []
- name: cube-insist-3
  object:
    shape: cube
    mass: 0.24413596353381933
    friction: 0.623469517663324
  sensor_noise: 1.0547551035733547
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.884604635003124
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.9453445011304566
    tremor: 0.04010647698125105
    rate: 8.893244584264517
  label: back
  faults: []
- name: cube-insist-4
  object:
    shape: cube
    mass: 0.10334892940908053
    friction: 0.7040395524691605
  sensor_noise: 1.3391151716717595
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.65878290480225
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.006341486607988056
    tremor: 0.06952552871056768
    rate: 2.743805157710275
  label: back
  faults: []
- name: cube-insist-5
  object:
    shape: cube
    mass: 0.14080322014793253
    friction: 0.9869396212518619
  sensor_noise: 1.2654854602940675
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.396495795515235
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.076908271975672
    tremor: 0.007588577027594123
    rate: 9.793343358923586
  label: back
  faults: []
- name: cube-insist-6
  object:
    shape: cube
    mass: 0.3658152113482385
    friction: 1.4353852234162119
  sensor_noise: 0.6379232212212966
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.8258088938785
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.298686837039355
    tremor: 0.052577021587919916
    rate: 5.947091711295796
  label: back
  faults: []
- name: cube-insist-7
  object:
    shape: cube
    mass: 0.1990690412171051
    friction: 0.9870125905141206
  sensor_noise: 1.7087145922394298
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.913577058584049
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.637043290156294
    tremor: 0.014850636701371843
    rate: 7.553416439915783
  label: back
  faults: []
- name: cube-insist-8
  object:
    shape: cube
    mass: 0.1626084336150978
    friction: 1.0484945468142426
  sensor_noise: 1.7874032301172453
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.219949174563436
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.1460839449758
    tremor: 0.021124860831634874
    rate: 9.974847315114154
  label: back
  faults: []
- name: cube-insist-9
  object:
    shape: cube
    mass: 0.22233782913179728
    friction: 0.6008496520773751
  sensor_noise: 1.3280217142734447
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.281195939752115
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.486244775553157
    tremor: 0.023017469357667235
    rate: 9.037228582887831
  label: back
  faults: []
- name: cube-insist-10
  object:
    shape: cube
    mass: 0.3769406845287411
    friction: 0.5854795586073646
  sensor_noise: 1.0173215197514303
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.968873568484609
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.151962019925312
    tremor: 0.016520650038695718
    rate: 7.232450188592388
  label: back
  faults: []
- name: cube-insist-11
  object:
    shape: cube
    mass: 0.38924461162107804
    friction: 0.7495728087512482
  sensor_noise: 1.7651566497815674
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.863593575643211
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.27625730040004
    tremor: 0.004909702152812247
    rate: 9.467085159343359
  label: back
  faults: []
- name: cube-insist-12
  object:
    shape: cube
    mass: 0.4415913574912594
    friction: 1.3512157280802564
  sensor_noise: 0.9367567380698034
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.166318650675027
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.750762178116036
    tremor: 0.021333094497555934
    rate: 6.511955747677614
  label: back
  faults: []
- name: cube-insist-13
  object:
    shape: cube
    mass: 0.3560474161929916
    friction: 1.2639630570029852
  sensor_noise: 1.2826001439993147
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.918626570364948
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.077318119643014
    tremor: 0.011365335814089059
    rate: 8.511917662558613
  label: back
  faults: []
- name: cube-insist-14
  object:
    shape: cube
    mass: 0.4804681821191338
    friction: 0.8278137504078718
  sensor_noise: 1.7545738763252696
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.463257924298294
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.39711096077126
    tremor: 0.01655943448909204
    rate: 3.3034075209237317
  label: back
  faults: []
- name: cube-insist-15
  object:
    shape: cube
    mass: 0.3654317926450101
    friction: 0.8835753208779463
  sensor_noise: 0.7362911062370842
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.8643154830546145
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.179602438205894
    tremor: 0.07813070589538904
    rate: 5.210321200978256
  label: back
  faults: []
- name: cube-approach-0
  object:
    shape: cube
    mass: 0.34753212043701903
    friction: 1.2506889699343589
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2805948798922262
    displacement:
    - 0.5014174147187306
    - 0.1286508193463463
    - 0.18827620348957172
    turn_deg:
    - 18.257554372725266
    - -21.669074532266606
    - 82.01182938181134
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.782332871875848
    onset: 1.8266811550153117
    duration: 1.6107636782909829
    rise: 0.7537620015037418
    off_axis_deg: 0.9895724115154159
    tremor: 0.05019844119942264
  label: approach
  faults: []
- name: cube-approach-1
  object:
    shape: cube
    mass: 0.18731295357703015
    friction: 1.2040612073652275
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8265357628311427
    displacement:
    - -0.12875848384480235
    - 0.3485310940672883
    - -0.19343081613967078
    turn_deg:
    - -3.375139219526562
    - 1.1331975112658514
    - 56.457130552756496
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.593340977007293
    onset: 1.923321966621909
    duration: 1.5462851911567541
    rise: 0.513473484571858
    off_axis_deg: 2.219803090176682
    tremor: 0.04503743955006452
  label: approach
  faults: []
- name: cube-approach-2
  object:
    shape: cube
    mass: 0.4895522881366472
    friction: 0.8885724948007505
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7996459588941124
    displacement:
    - 0.08703472411926245
    - -0.3441770514142785
    - -0.008422256115181945
    turn_deg:
    - -0.7223175031996706
    - 0.28758708007192646
    - 89.49390922711362
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1396223864287993
    onset: 1.88042961144349
    duration: 2.0593193539866155
    rise: 0.7079325273378634
    off_axis_deg: 0.03895550134825232
    tremor: 0.03950412671596939
  label: approach
  faults: []
- name: cube-approach-3
  object:
    shape: cube
    mass: 0.34804195441711455
    friction: 1.1815706445687415
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1574815241650558
    displacement:
    - -0.4275332609262231
    - 0.30511541863339037
    - -0.2508189620525877
    turn_deg:
    - 17.639189894292187
    - 3.6155890159799084
    - 89.97696637918713
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.041865197202341
    onset: 2.1229679038685907
    duration: 1.1837926745659195
    rise: 0.3343577408268934
    off_axis_deg: 17.97587200513557
    tremor: 0.03632315116185442
  label: approach
  faults: []
- name: cube-approach-4
  object:
    shape: cube
    mass: 0.45205033073255074
    friction: 0.7491796645666559
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9425582328422705
    displacement:
    - -0.030289344071524307
    - -0.2823971493503764
    - -0.33612547246513536
    turn_deg:
    - -13.025872081934798
    - -0.5366592336547353
    - 23.018720680563064
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.842542515174317
    onset: 2.344285804030064
    duration: 1.871402819236224
    rise: 0.6012298545201955
    off_axis_deg: 0.1718760989110013
    tremor: 0.055812420982542583
  label: approach
  faults: []
- name: cube-approach-5
  object:
    shape: cube
    mass: 0.12417101956670142
    friction: 0.7579678518647239
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9253811475570575
    displacement:
    - 0.4194492286022
    - -0.07189514947326174
    - 0.2710036690244062
    turn_deg:
    - 6.507461245190192
    - 11.27972944170283
    - 73.59198767229788
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.285751953436345
    onset: 1.8958840791600837
    duration: 2.0224096805642735
    rise: 0.7981714822394066
    off_axis_deg: 9.730680654457082
    tremor: 0.04561438364071643
  label: approach
  faults: []
- name: cube-approach-6
  object:
    shape: cube
    mass: 0.3693495453076668
    friction: 1.1924313660176646
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.719340085985693
    displacement:
    - 0.0035685609282654217
    - 0.05606618355176824
    - -0.23165877343123414
    turn_deg:
    - -0.25865821232442565
    - 1.4201531853760199
    - -4.114390034174875
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7744691458551394
    onset: 1.6166734713825663
    duration: 1.4053606964440495
    rise: 0.3553866810392937
    off_axis_deg: 14.317338414412227
    tremor: 0.03927915537618784
  label: approach
  faults: []
- name: cube-approach-7
  object:
    shape: cube
    mass: 0.3340250162326976
    friction: 1.2192978732167252
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0852265181950655
    displacement:
    - -0.4609935012634807
    - 0.07192321975605913
    - 0.1041155408669438
    turn_deg:
    - 19.987592169558074
    - 22.244559843691253
    - -78.97869547599437
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.307904865977321
    duration: 1.9747630749433414
    rise: 0.7283460817692633
    off_axis_deg: 17.415871199299392
    tremor: 0.006203570388239337
  label: approach
  faults: []
- name: cube-approach-8
  object:
    shape: cube
    mass: 0.4086693395152517
    friction: 0.8210063177271075
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.107236936935347
    displacement:
    - -0.07790409002749255
    - 0.3928996181645975
    - 0.09419242784605418
    turn_deg:
    - 11.808762450240941
    - 22.428244504398588
    - 68.1186523972276
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.756502818115379
    onset: 1.9265794204106508
    duration: 1.9997365288252371
    rise: 0.5594274512063226
    off_axis_deg: 18.153043493850078
    tremor: 0.00970434848726888
  label: approach
  faults: []
- name: cube-approach-9
  object:
    shape: cube
    mass: 0.47626952088823754
    friction: 1.1958779513201763
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2209197702407786
    displacement:
    - -0.34274765691374454
    - 0.07521508841712381
    - 0.4482235603639068
    turn_deg:
    - -10.565020744025173
    - -17.658036803529395
    - -20.747663026519717
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.262630187634809
    onset: 1.9171411547001578
    duration: 1.4491359046520476
    rise: 0.5804595042530089
    off_axis_deg: 16.110024260167016
    tremor: 0.03903453688156065
  label: approach
  faults: []
- name: cube-approach-10
  object:
    shape: cube
    mass: 0.4681257569465071
    friction: 1.237818440013523
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0400932716328775
    displacement:
    - -0.12059954795353217
    - 0.27937655830500985
    - 0.16146045482352406
    turn_deg:
    - 15.758971902042086
    - 10.124015895822689
    - -41.99118536560282
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.1343109372029776
    duration: 1.6453069523193022
    rise: 0.36126453399238045
    off_axis_deg: 6.454841245384566
    tremor: 0.020415440223719408
  label: approach
  faults: []
- name: cube-approach-11
  object:
    shape: cube
    mass: 0.2881567943493186
    friction: 1.084522063281769
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1734264324662207
    displacement:
    - -0.3665935790272108
    - 0.05736201860238268
    - 0.29702359316692256
    turn_deg:
    - -22.7044368380419
    - -6.073520125283172
    - 67.764345724822
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4432166008257514
    onset: 2.15072833705206
    duration: 1.695765694412032
    rise: 0.3487910303683326
    off_axis_deg: 8.998520616279182
    tremor: 0.04875955784758016
  label: approach
  faults: []
- name: cube-approach-12
  object:
    shape: cube
    mass: 0.32304402919496095
    friction: 1.2126758791006798
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9586564114798568
    displacement:
    - -0.22626203042595536
    - -0.21153977350808686
    - -0.26536336548133527
    turn_deg:
    - -14.702895973814403
    - -19.493761191165675
    - -72.92452624217162
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.79013288159573
    onset: 2.123399335773332
    duration: 2.1327158643310886
    rise: 0.7206286177995107
    off_axis_deg: 8.812712375089323
    tremor: 0.031094201056999112
  label: approach
  faults: []
- name: cube-approach-13
  object:
    shape: cube
    mass: 0.10293051696899605
    friction: 0.5301773227118414
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8246912431679516
    displacement:
    - -0.3751277629119013
    - 0.11317561230929064
    - -0.05940256027080267
    turn_deg:
    - 12.3132662220528
    - -23.25990221464804
    - -14.580042442814957
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8458580003768748
    onset: 1.3894944485586205
    duration: 1.6493721223672293
    rise: 0.44158904427639
    off_axis_deg: 5.727139977990041
    tremor: 0.03340122001890755
  label: approach
  faults: []
- name: cube-approach-14
  object:
    shape: cube
    mass: 0.34808329935813936
    friction: 0.6268201454266638
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9986453444366433
    displacement:
    - 0.16021894472952092
    - -0.32584843535430835
    - -0.19309401408997715
    turn_deg:
    - 10.243564071848487
    - -22.103456513264863
    - 67.2199858218977
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.608220973295168
    onset: 1.9532208097067216
    duration: 1.683796644907885
    rise: 0.6175542611389004
    off_axis_deg: 0.223021246836006
    tremor: 0.026502592728733197
  label: approach
  faults: []
- name: cube-approach-15
  object:
    shape: cube
    mass: 0.059849383513010626
    friction: 0.5763763015016363
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8496622551348452
    displacement:
    - -0.020540915814614886
    - 0.16225485127446115
    - -0.4524562341703101
    turn_deg:
    - -7.5007326617608
    - -19.724346963344125
    - -60.252700213306795
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.868066624457558
    onset: 1.5903214102892247
    duration: 1.94992838480355
    rise: 0.708228202868971
    off_axis_deg: 17.83680564260532
    tremor: 0.07875760161343136
  label: approach
  faults: []
- name: cube-sequence-front-up
  object:
    shape: cube
    mass: 0.08612934763534275
    friction: 1.2344772702123086
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.17305866808324
    onset: 0.5
    duration: 1.6150668707358178
    rise: 0.33527626515153885
    off_axis_deg: 11.675607188602893
    tremor: 0.0011988230480841455
  - kind: pull
    direction: up
    magnitude: 1.4355503654652826
    onset: 2.915066870735818
    duration: 1.6668493897612762
    rise: 0.2984874076321953
    off_axis_deg: 12.311146214867513
    tremor: 0.013344502483585714
  - kind: pull
    direction: back
    magnitude: 2.361284697351734
    onset: 5.381916260497094
    duration: 1.722224118859942
    rise: 0.2465464763661749
    off_axis_deg: 14.670755322255602
    tremor: 0.0039681130424675005
  label: sequence
  faults: []
- name: cube-sequence-front-down
  object:
    shape: cube
    mass: 0.1528824633791755
    friction: 0.7167520961156213
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.1759629373412763
    onset: 0.5
    duration: 1.7645396214595603
    rise: 0.6583415211424037
    off_axis_deg: 14.197237898557042
    tremor: 0.06376394550429813
  - kind: pull
    direction: down
    magnitude: 2.716980568842703
    onset: 3.06453962145956
    duration: 1.7349206659820509
    rise: 0.523118978193237
    off_axis_deg: 13.20205210743646
    tremor: 0.06858733540945627
  - kind: pull
    direction: back
    magnitude: 3.0773804880710394
    onset: 5.599460287441611
    duration: 1.726224036718441
    rise: 0.3111015451992846
    off_axis_deg: 19.443482200888198
    tremor: 0.06434701889063726
  label: sequence
  faults: []
- name: cube-sequence-front-twist
  object:
    shape: cube
    mass: 0.0884175416664652
    friction: 0.5229255672329147
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.055454817380978
    onset: 0.5
    duration: 1.712776278112282
    rise: 0.5877721918172121
    off_axis_deg: 19.330610981672795
    tremor: 0.03656513008900073
  - kind: torque
    axis: pitch
    magnitude: 0.013148619695464672
    onset: 3.012776278112282
    duration: 1.4601698303920239
    rise: 0.4835861578253156
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.256452267126895
    onset: 5.272946108504306
    duration: 1.6406438952787545
    rise: 0.5895365473092825
    off_axis_deg: 2.0585869016010516
    tremor: 0.07636517393108774
  label: sequence
  faults: []
- name: cube-sequence-front-bump
  object:
    shape: cube
    mass: 0.13977364693741495
    friction: 0.5008290274673537
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.2472417696304121
    onset: 0.5
    duration: 1.2131144182000189
    rise: 0.39428389537694475
    off_axis_deg: 19.234424693658834
    tremor: 0.025239413864291328
  - kind: impulse
    direction: right
    magnitude: 8.435882098417796
    onset: 2.513114418200019
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.5200942756301097
    onset: 3.3331144182000187
    duration: 1.5139420446398717
    rise: 0.3864173746711761
    off_axis_deg: 19.08728715909523
    tremor: 0.07831159792830064
  label: sequence
  faults: []
- name: cube-sequence-up-front
  object:
    shape: cube
    mass: 0.43197697804091
    friction: 1.491555235340169
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.262681633881187
    onset: 0.5
    duration: 1.529062393400274
    rise: 0.6083102577947408
    off_axis_deg: 4.773520941470086
    tremor: 0.04400404197125805
  - kind: pull
    direction: front
    magnitude: 2.3537917992365767
    onset: 2.8290623934002737
    duration: 1.488085796413323
    rise: 0.22728214804627567
    off_axis_deg: 14.53724862829816
    tremor: 0.02141460812272933
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.117148189813596
    duration: 1.9478041826905017
    rise: 0.76962247135582
    off_axis_deg: 19.25782724473482
    tremor: 0.049195639003649955
  label: sequence
  faults: []
- name: cube-sequence-up-down
  object:
    shape: cube
    mass: 0.25364328623779503
    friction: 0.5732926702826162
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.0816006133368767
    onset: 0.5
    duration: 1.5228235943212283
    rise: 0.3751158071147827
    off_axis_deg: 0.5391820622427335
    tremor: 0.06920324058654756
  - kind: pull
    direction: down
    magnitude: 4.975185013519077
    onset: 2.8228235943212283
    duration: 1.4547212732309531
    rise: 0.6149178530130295
    off_axis_deg: 19.467325104932385
    tremor: 0.0277228725808306
  - kind: pull
    direction: back
    magnitude: 2.8591355501054387
    onset: 5.077544867552182
    duration: 1.3169381930626725
    rise: 0.30602739380717087
    off_axis_deg: 6.3866945437859535
    tremor: 0.01995338335647377
  label: sequence
  faults: []
- name: cube-sequence-up-twist
  object:
    shape: cube
    mass: 0.44148946443711606
    friction: 0.6038711729964328
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.0977977329044184
    onset: 0.5
    duration: 1.465409506680658
    rise: 0.43744834185266523
    off_axis_deg: 7.0673591198318615
    tremor: 0.02372437437317033
  - kind: torque
    axis: roll
    magnitude: 0.033354729974311124
    onset: 2.7654095066806583
    duration: 1.3761033725072047
    rise: 0.3738372141433822
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.941512879187862
    duration: 1.86624663264808
    rise: 0.728847337378429
    off_axis_deg: 11.849389820655546
    tremor: 0.06241126569101037
  label: sequence
  faults: []
- name: cube-sequence-up-bump
  object:
    shape: cube
    mass: 0.14770254704717556
    friction: 1.0592442563963662
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.904938526276481
    onset: 0.5
    duration: 1.7667411387464056
    rise: 0.7059496222857597
    off_axis_deg: 6.036511298146916
    tremor: 0.029253542949972646
  - kind: impulse
    direction: front
    magnitude: 7.089192883537897
    onset: 3.066741138746406
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.9593461964819574
    onset: 3.886741138746406
    duration: 1.6583507440151015
    rise: 0.608414932446361
    off_axis_deg: 6.000391322085736
    tremor: 0.05085937923504651
  label: sequence
  faults: []
- name: cube-sequence-down-front
  object:
    shape: cube
    mass: 0.2028353646723463
    friction: 1.2566768839261613
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.8822913236849685
    onset: 0.5
    duration: 1.577518742736998
    rise: 0.4995768095526467
    off_axis_deg: 17.995130353723127
    tremor: 0.035484114688618576
  - kind: pull
    direction: front
    magnitude: 1.3524106244709841
    onset: 2.8775187427369984
    duration: 1.4285564700120503
    rise: 0.21884313279588405
    off_axis_deg: 14.48770896927105
    tremor: 0.009381440381428527
  - kind: pull
    direction: back
    magnitude: 3.1126319482440787
    onset: 5.106075212749048
    duration: 1.1529911325132443
    rise: 0.2843535969513204
    off_axis_deg: 10.204423695315954
    tremor: 0.03001038207305129
  label: sequence
  faults: []
- name: cube-sequence-down-up
  object:
    shape: cube
    mass: 0.19183591443877784
    friction: 1.0375957060596324
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.5140970438358385
    onset: 0.5
    duration: 1.5732236040825343
    rise: 0.36116759377457636
    off_axis_deg: 18.511716917612937
    tremor: 0.029653237161543507
  - kind: pull
    direction: up
    magnitude: 2.745980699451586
    onset: 2.8732236040825345
    duration: 1.456706416294557
    rise: 0.5988755284445091
    off_axis_deg: 5.483872953081108
    tremor: 0.022298993893346008
  - kind: pull
    direction: back
    magnitude: 2.507037254700543
    onset: 5.129930020377091
    duration: 2.0151065099761505
    rise: 0.5505296147298462
    off_axis_deg: 12.046224948805662
    tremor: 0.07161433035000074
  label: sequence
  faults: []
- name: cube-sequence-down-twist
  object:
    shape: cube
    mass: 0.4798876760151528
    friction: 0.5664418076492569
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.903670302455637
    onset: 0.5
    duration: 1.8428244734694408
    rise: 0.48570221409860104
    off_axis_deg: 14.92851103890803
    tremor: 0.07507806464607077
  - kind: torque
    axis: yaw
    magnitude: 0.024844237214655777
    onset: 3.1428244734694406
    duration: 0.9411418966591143
    rise: 0.2252253934862067
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.22709152489226
    onset: 4.8839663701285545
    duration: 1.649638307215688
    rise: 0.41201427839092836
    off_axis_deg: 9.971195767826885
    tremor: 0.0033083101056354015
  label: sequence
  faults: []
- name: cube-sequence-down-bump
  object:
    shape: cube
    mass: 0.14108189569891097
    friction: 1.327369117620484
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.614473087913359
    onset: 0.5
    duration: 1.3251844019145274
    rise: 0.48267755103613974
    off_axis_deg: 9.643685924699632
    tremor: 0.03380441201147473
  - kind: impulse
    direction: left
    magnitude: 4.167434258237222
    onset: 2.6251844019145274
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.5154531163760225
    onset: 3.4451844019145277
    duration: 1.903855885197253
    rise: 0.6082458540990916
    off_axis_deg: 6.122627301648967
    tremor: 0.07978132252733562
  label: sequence
  faults: []
- name: cube-sequence-twist-front
  object:
    shape: cube
    mass: 0.49633371700242873
    friction: 1.0279731988934013
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.019171666384393476
    onset: 0.5
    duration: 1.0036597755829142
    rise: 0.27798941138967803
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.0211559040837472
    onset: 2.303659775582914
    duration: 1.4699809787251472
    rise: 0.30592933777009934
    off_axis_deg: 4.346283074952697
    tremor: 0.04133959944897046
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.5736407543080615
    duration: 1.8610306744587075
    rise: 0.5181191577982505
    off_axis_deg: 19.838200514435364
    tremor: 0.059409480219790825
  label: sequence
  faults: []
- name: cube-sequence-twist-up
  object:
    shape: cube
    mass: 0.17349899581832517
    friction: 1.4648739820652295
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.021042563770074053
    onset: 0.5
    duration: 1.0929797876291065
    rise: 0.23799168055416306
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.946452738656647
    onset: 2.3929797876291063
    duration: 1.5026756128673848
    rise: 0.3382969714924795
    off_axis_deg: 5.881902363224363
    tremor: 0.05761161203145654
  - kind: pull
    direction: back
    magnitude: 4.968969910355046
    onset: 4.695655400496491
    duration: 1.7961019718007534
    rise: 0.62757114854477
    off_axis_deg: 0.5416908520547858
    tremor: 0.04625415911118881
  label: sequence
  faults: []
- name: cube-sequence-twist-down
  object:
    shape: cube
    mass: 0.33130346051452864
    friction: 1.446399517147027
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.021473949927850344
    onset: 0.5
    duration: 1.2174902484414023
    rise: 0.23571822253949853
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.4693830742769403
    onset: 2.517490248441402
    duration: 1.9763204013076097
    rise: 0.578773037399245
    off_axis_deg: 8.747463766799301
    tremor: 0.029947744357759022
  - kind: pull
    direction: back
    magnitude: 3.96659230937965
    onset: 5.293810649749012
    duration: 1.177287467173437
    rise: 0.22997855779181042
    off_axis_deg: 6.541137219823543
    tremor: 0.01770744374358384
  label: sequence
  faults: []
- name: cube-sequence-twist-bump
  object:
    shape: cube
    mass: 0.4125160328846071
    friction: 0.8634573059307928
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.016863391582609372
    onset: 0.5
    duration: 0.9342887300610313
    rise: 0.22153294875580787
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: right
    magnitude: 8.188296005932825
    onset: 2.2342887300610315
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.370815553214578
    onset: 3.0542887300610317
    duration: 1.3547983417073826
    rise: 0.3760494678869891
    off_axis_deg: 18.714440664515514
    tremor: 0.004906371037907782
  label: sequence
  faults: []
- name: cube-sequence-bump-front
  object:
    shape: cube
    mass: 0.40371044132451106
    friction: 0.5915852297384036
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 4.67974990554726
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.383739568291219
    onset: 1.32
    duration: 1.4289423044472418
    rise: 0.4541687356852127
    off_axis_deg: 18.619566702254374
    tremor: 0.014728376352784922
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.548942304447242
    duration: 1.7955983697326034
    rise: 0.47383211946642795
    off_axis_deg: 19.375578582957196
    tremor: 0.05522472627999255
  label: sequence
  faults: []
- name: cube-sequence-bump-up
  object:
    shape: cube
    mass: 0.4692485544335707
    friction: 0.6122031993346754
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.078603369949549
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.365234857827415
    onset: 1.32
    duration: 1.7981974220539787
    rise: 0.4990626020961681
    off_axis_deg: 19.83586349587332
    tremor: 0.005489771625449835
  - kind: pull
    direction: back
    magnitude: 2.6865388421145053
    onset: 3.9181974220539786
    duration: 1.525835424018632
    rise: 0.5487636809549316
    off_axis_deg: 3.099767057830647
    tremor: 0.074537560896266
  label: sequence
  faults: []
- name: cube-sequence-bump-down
  object:
    shape: cube
    mass: 0.4578477117394013
    friction: 1.0920490904171105
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.44047325080215
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.7425127567644547
    onset: 1.32
    duration: 1.2740724297338268
    rise: 0.23781465112007805
    off_axis_deg: 16.886641386685376
    tremor: 0.00511312826519152
  - kind: pull
    direction: back
    magnitude: 2.4214421969075355
    onset: 3.3940724297338267
    duration: 1.5072459358206982
    rise: 0.5665170097482197
    off_axis_deg: 15.07577524134602
    tremor: 0.07001214274326883
  label: sequence
  faults: []
- name: cube-sequence-bump-twist
  object:
    shape: cube
    mass: 0.3861332501264438
    friction: 1.027273277100897
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 3.8096226791741463
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: pitch
    magnitude: 0.011769665457378667
    onset: 1.32
    duration: 1.563201982966694
    rise: 0.5443462215497582
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.844407332573764
    onset: 3.683201982966694
    duration: 1.953583274862007
    rise: 0.7016729235935788
    off_axis_deg: 10.537855872198476
    tremor: 0.04908080268181868
  label: sequence
  faults: []
- name: cylinder-back-0
  object:
    shape: cylinder
    mass: 0.46840196936847683
    friction: 0.9541281409275026
  sensor_noise: 1.4447528861383796
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9223790508330483
    onset: 0.5
    duration: 1.7120314679834188
    rise: 0.7142815767505981
    off_axis_deg: 19.74020973931623
    tremor: 0.02189603061977244
  label: back
  faults: []
- name: cylinder-back-1
  object:
    shape: cylinder
    mass: 0.27263937595194293
    friction: 0.6344484993103898
  sensor_noise: 1.3606342678920968
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6863015233572116
    onset: 0.5
    duration: 1.7110191436416222
    rise: 0.5945581213644557
    off_axis_deg: 7.547269010378271
    tremor: 0.023453164762741167
  label: back
  faults: []
- name: cylinder-back-2
  object:
    shape: cylinder
    mass: 0.2412155201244537
    friction: 1.1589811594460826
  sensor_noise: 1.5172230117309549
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.4512768582577875
    onset: 0.5
    duration: 1.322817796004407
    rise: 0.45019203656204726
    off_axis_deg: 15.212003202517561
    tremor: 0.05936819926179979
  label: back
  faults: []
- name: cylinder-back-3
  object:
    shape: cylinder
    mass: 0.09554642823208076
    friction: 1.3690430261531072
  sensor_noise: 1.9052379573332865
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.2536747713709384
    onset: 0.5
    duration: 1.4991453563344108
    rise: 0.34454947324691
    off_axis_deg: 11.411902508411217
    tremor: 0.009022218600500134
  label: back
  faults: []
- name: cylinder-back-4
  object:
    shape: cylinder
    mass: 0.4973983819097632
    friction: 1.381004218351622
  sensor_noise: 0.6755792128248066
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.96357114433054
    onset: 0.5
    duration: 1.8908084606433189
    rise: 0.4288744674969172
    off_axis_deg: 2.192418838832777
    tremor: 0.028881729598302215
  label: back
  faults: []
- name: cylinder-back-5
  object:
    shape: cylinder
    mass: 0.2641108586996222
    friction: 1.413730454549745
  sensor_noise: 1.5766561130176115
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.48298535380435
    onset: 0.5
    duration: 1.9443763236155103
    rise: 0.6434901741438475
    off_axis_deg: 12.073873863597061
    tremor: 0.06795896142693474
  label: back
  faults: []
- name: cylinder-back-6
  object:
    shape: cylinder
    mass: 0.44175231729732306
    friction: 1.2674595707928757
  sensor_noise: 1.072719634866893
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.31982705518038
    onset: 0.5
    duration: 1.7366806806073436
    rise: 0.3967630059350128
    off_axis_deg: 9.955779855724082
    tremor: 0.025675380756802903
  label: back
  faults: []
- name: cylinder-back-7
  object:
    shape: cylinder
    mass: 0.17013364570100786
    friction: 0.7723544915372431
  sensor_noise: 1.526174304965553
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.429278581427924
    onset: 0.5
    duration: 1.9185965825445639
    rise: 0.5312147712435025
    off_axis_deg: 9.05480175169949
    tremor: 0.023856941055784935
  label: back
  faults: []
- name: cylinder-back-8
  object:
    shape: cylinder
    mass: 0.43152472639017037
    friction: 0.9279821558146263
  sensor_noise: 0.8194265948076915
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.988726477728475
    onset: 0.5
    duration: 1.8389032794759306
    rise: 0.727869618145889
    off_axis_deg: 16.63193993089246
    tremor: 0.01272304610424393
  label: back
  faults: []
- name: cylinder-back-9
  object:
    shape: cylinder
    mass: 0.29525294363796867
    friction: 0.8933115421938045
  sensor_noise: 0.5527478697461149
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.5898617991840962
    onset: 0.5
    duration: 1.525450929766992
    rise: 0.6617587520740538
    off_axis_deg: 16.323467458820428
    tremor: 0.0068402553212380465
  label: back
  faults: []
- name: cylinder-back-10
  object:
    shape: cylinder
    mass: 0.29101419584184884
    friction: 0.6306935257940429
  sensor_noise: 1.4034943253665526
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.209038174574951
    onset: 0.5
    duration: 1.451190297131986
    rise: 0.2525755540148747
    off_axis_deg: 8.955665531289768
    tremor: 0.03149321165817076
  label: back
  faults: []
- name: cylinder-back-11
  object:
    shape: cylinder
    mass: 0.10485081334313197
    friction: 0.9662321310981294
  sensor_noise: 1.722713800161462
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.9015082009098747
    onset: 0.5
    duration: 1.4840087100273531
    rise: 0.5278121728006542
    off_axis_deg: 11.028865299732193
    tremor: 0.047118747124077286
  label: back
  faults: []
- name: cylinder-back-12
  object:
    shape: cylinder
    mass: 0.22371947859921276
    friction: 1.122263807271926
  sensor_noise: 1.5878534735193057
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0053299105354854
    onset: 0.5
    duration: 2.028461676575872
    rise: 0.539988706191695
    off_axis_deg: 12.356357501199946
    tremor: 0.009969275974816583
  label: back
  faults: []
- name: cylinder-back-13
  object:
    shape: cylinder
    mass: 0.21574196083238967
    friction: 1.1010896756233746
  sensor_noise: 1.131481382221097
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.813661466495127
    onset: 0.5
    duration: 1.5307695103345023
    rise: 0.32293377065075646
    off_axis_deg: 0.6066780889041845
    tremor: 0.06174768348181834
  label: back
  faults: []
- name: cylinder-back-14
  object:
    shape: cylinder
    mass: 0.34379957106815784
    friction: 1.1293857191079117
  sensor_noise: 0.7835977378606391
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.609952717334959
    onset: 0.5
    duration: 1.2542355497262034
    rise: 0.30496277570462155
    off_axis_deg: 2.5309603246035928
    tremor: 0.02155244644959123
  label: back
  faults: []
- name: cylinder-back-15
  object:
    shape: cylinder
    mass: 0.09814495805542435
    friction: 1.4995738841393687
  sensor_noise: 0.6589577148633561
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.367464400758707
    onset: 0.5
    duration: 1.7416495316329728
    rise: 0.29471129216621805
    off_axis_deg: 8.196200624512407
    tremor: 0.06897752367391863
  label: back
  faults: []
- name: cylinder-front-0
  object:
    shape: cylinder
    mass: 0.39740441800909354
    friction: 1.2088859034088508
  sensor_noise: 1.6618205962604848
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.9291292550926644
    onset: 0.5
    duration: 1.6941228557624624
    rise: 0.4112415268927108
    off_axis_deg: 7.630601165479678
    tremor: 0.072740423556502
  label: front
  faults: []
- name: cylinder-front-1
  object:
    shape: cylinder
    mass: 0.1886978665291888
    friction: 0.8651316602461562
  sensor_noise: 1.7223710955522231
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.1422127145984198
    onset: 0.5
    duration: 1.099406163133768
    rise: 0.2550044900649896
    off_axis_deg: 12.127983672043413
    tremor: 0.052895003419384565
  label: front
  faults: []
- name: cylinder-front-2
  object:
    shape: cylinder
    mass: 0.24629676955278773
    friction: 0.8681637953972113
  sensor_noise: 1.5931713261352702
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.6775188114999824
    onset: 0.5
    duration: 1.9502494766237541
    rise: 0.7822582202774047
    off_axis_deg: 1.3029144614819987
    tremor: 0.07315236300695585
  label: front
  faults: []
- name: cylinder-front-3
  object:
    shape: cylinder
    mass: 0.2809124764140832
    friction: 0.7639955644697765
  sensor_noise: 0.7588129875905927
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.9668690955034793
    onset: 0.5
    duration: 1.6823571422270414
    rise: 0.5765908327806939
    off_axis_deg: 14.497212510249655
    tremor: 0.028093979571473107
  label: front
  faults: []
- name: cylinder-front-4
  object:
    shape: cylinder
    mass: 0.08661836275675308
    friction: 0.5878805361537844
  sensor_noise: 0.5435672023219562
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.074789147222933
    onset: 0.5
    duration: 1.7100820917362456
    rise: 0.4165038027346339
    off_axis_deg: 18.55061875360083
    tremor: 0.017790466018764838
  label: front
  faults: []
- name: cylinder-front-5
  object:
    shape: cylinder
    mass: 0.28376080535334886
    friction: 0.937368397173734
  sensor_noise: 0.5357524315736558
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.19066466357012
    onset: 0.5
    duration: 1.565184374926456
    rise: 0.6347502997056826
    off_axis_deg: 13.419358649788135
    tremor: 0.03381532652112326
  label: front
  faults: []
- name: cylinder-front-6
  object:
    shape: cylinder
    mass: 0.49090115105623044
    friction: 0.5704227682392058
  sensor_noise: 1.3510633602755173
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.9602761774812185
    onset: 0.5
    duration: 1.62150165778101
    rise: 0.6487468601498396
    off_axis_deg: 9.452114783014858
    tremor: 0.053833829125342736
  label: front
  faults: []
- name: cylinder-front-7
  object:
    shape: cylinder
    mass: 0.43370382722172596
    friction: 0.6757897967655132
  sensor_noise: 1.467696521545465
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.5169794148623619
    onset: 0.5
    duration: 2.0773581154833183
    rise: 0.7162084032969431
    off_axis_deg: 5.227667622883223
    tremor: 0.02094176646525354
  label: front
  faults: []
- name: cylinder-front-8
  object:
    shape: cylinder
    mass: 0.49792149395763646
    friction: 1.4945585612609151
  sensor_noise: 0.8659282204920229
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.8700024067144048
    onset: 0.5
    duration: 1.5831703782844886
    rise: 0.6685220145369828
    off_axis_deg: 15.16924552735405
    tremor: 0.016031843797302364
  label: front
  faults: []
- name: cylinder-front-9
  object:
    shape: cylinder
    mass: 0.0977241176863658
    friction: 1.3130988147973992
  sensor_noise: 1.7028388652425712
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.7602308738096446
    onset: 0.5
    duration: 1.1976326319890997
    rise: 0.36231527783744555
    off_axis_deg: 6.128583642282943
    tremor: 0.052570484550294116
  label: front
  faults: []
- name: cylinder-front-10
  object:
    shape: cylinder
    mass: 0.21559732604923254
    friction: 1.195850596060114
  sensor_noise: 1.222563895018602
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.095456520516773
    onset: 0.5
    duration: 1.6197838899328727
    rise: 0.4471495091094385
    off_axis_deg: 14.2922430658604
    tremor: 0.0293888453666335
  label: front
  faults: []
- name: cylinder-front-11
  object:
    shape: cylinder
    mass: 0.43720534681355394
    friction: 0.9272628289054187
  sensor_noise: 1.0540796825478416
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.1474243208423225
    onset: 0.5
    duration: 2.1774584977677867
    rise: 0.7706465184630875
    off_axis_deg: 12.58729421854925
    tremor: 0.0740035416132399
  label: front
  faults: []
- name: cylinder-front-12
  object:
    shape: cylinder
    mass: 0.40847918256497107
    friction: 1.4417000946916412
  sensor_noise: 1.8124767493350138
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.5740299186070854
    onset: 0.5
    duration: 1.7436723537777339
    rise: 0.2843791779566321
    off_axis_deg: 7.14273691406536
    tremor: 0.0011561491951547077
  label: front
  faults: []
- name: cylinder-front-13
  object:
    shape: cylinder
    mass: 0.24864190497034544
    friction: 0.5519958202693233
  sensor_noise: 1.1970514033280364
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.2669683857554155
    onset: 0.5
    duration: 1.8139045223458798
    rise: 0.5708788681519067
    off_axis_deg: 15.157739092417488
    tremor: 0.06351503886697296
  label: front
  faults: []
- name: cylinder-front-14
  object:
    shape: cylinder
    mass: 0.45111681336458737
    friction: 0.7020675658725624
  sensor_noise: 0.5519614995393916
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.502006530233122
    onset: 0.5
    duration: 1.7117443517313555
    rise: 0.3927573097917497
    off_axis_deg: 16.115443660555048
    tremor: 0.05602602750008504
  label: front
  faults: []
- name: cylinder-front-15
  object:
    shape: cylinder
    mass: 0.3170345726659603
    friction: 1.0862424908077548
  sensor_noise: 1.344789359823082
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.3108821829249186
    onset: 0.5
    duration: 1.3287693221702226
    rise: 0.4130194256786504
    off_axis_deg: 12.51694622491508
    tremor: 0.05093534936516963
  label: front
  faults: []
- name: cylinder-up-0
  object:
    shape: cylinder
    mass: 0.4740240115661996
    friction: 0.782728656813478
  sensor_noise: 0.7942979509379211
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.432740698867473
    onset: 0.5
    duration: 1.9382352451264846
    rise: 0.7872436907291651
    off_axis_deg: 8.453355267152261
    tremor: 0.015451030237638231
  label: up
  faults: []
- name: cylinder-up-1
  object:
    shape: cylinder
    mass: 0.1199104828430611
    friction: 0.5365613265804897
  sensor_noise: 1.8816278623066318
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.72591602781666
    onset: 0.5
    duration: 1.2395019279392057
    rise: 0.41381710821397005
    off_axis_deg: 10.890843506212333
    tremor: 0.031279212369101056
  label: up
  faults: []
- name: cylinder-up-2
  object:
    shape: cylinder
    mass: 0.35735877324066206
    friction: 1.2017085521845794
  sensor_noise: 1.0315556379094906
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.1152492441828437
    onset: 0.5
    duration: 2.078070184039572
    rise: 0.6782907782636376
    off_axis_deg: 1.475485106389256
    tremor: 0.04145809396583754
  label: up
  faults: []
- name: cylinder-up-3
  object:
    shape: cylinder
    mass: 0.10774324513170472
    friction: 0.6479915187105413
  sensor_noise: 1.010443879438781
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.827995067221953
    onset: 0.5
    duration: 1.3351803644571052
    rise: 0.375316739347459
    off_axis_deg: 18.879188356958384
    tremor: 0.03971060779506681
  label: up
  faults: []
- name: cylinder-up-4
  object:
    shape: cylinder
    mass: 0.25110686471700827
    friction: 0.5715267004227196
  sensor_noise: 0.6323662368114961
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.897668145929211
    onset: 0.5
    duration: 1.6678460909307082
    rise: 0.7646439853957985
    off_axis_deg: 17.741317637350352
    tremor: 0.04228317832011693
  label: up
  faults: []
- name: cylinder-up-5
  object:
    shape: cylinder
    mass: 0.18295443745516327
    friction: 0.6566482081568288
  sensor_noise: 1.459599950570305
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.2154360369215227
    onset: 0.5
    duration: 1.6260321195916538
    rise: 0.6643734747200256
    off_axis_deg: 16.584433141866594
    tremor: 0.010216138784121842
  label: up
  faults: []
- name: cylinder-up-6
  object:
    shape: cylinder
    mass: 0.4305823325832173
    friction: 1.1711866947222518
  sensor_noise: 0.7910071732871775
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.687133179532765
    onset: 0.5
    duration: 1.2296407160049774
    rise: 0.2904952933534045
    off_axis_deg: 16.80221290344377
    tremor: 0.0015095153068000666
  label: up
  faults: []
- name: cylinder-up-7
  object:
    shape: cylinder
    mass: 0.08982781768452291
    friction: 0.656739020424327
  sensor_noise: 1.6359580970031444
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.7199580367468044
    onset: 0.5
    duration: 1.2467798753968102
    rise: 0.25432650695221193
    off_axis_deg: 15.257441857570257
    tremor: 0.004377191928422794
  label: up
  faults: []
- name: cylinder-up-8
  object:
    shape: cylinder
    mass: 0.2814637052457858
    friction: 0.9452415571391308
  sensor_noise: 0.533178787353406
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.2760891266429635
    onset: 0.5
    duration: 1.488558087629746
    rise: 0.3777890765581756
    off_axis_deg: 15.77776884863898
    tremor: 0.004035088640326414
  label: up
  faults: []
- name: cylinder-up-9
  object:
    shape: cylinder
    mass: 0.30691376422446287
    friction: 0.792146248432633
  sensor_noise: 1.6480297772772643
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.5837792916399147
    onset: 0.5
    duration: 1.7108538218249159
    rise: 0.7277151153551196
    off_axis_deg: 0.2454810856341494
    tremor: 0.00899800066414297
  label: up
  faults: []
- name: cylinder-up-10
  object:
    shape: cylinder
    mass: 0.4202765682906508
    friction: 1.2466490279354883
  sensor_noise: 0.8274264025499652
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.8864310331623217
    onset: 0.5
    duration: 1.9310174662953241
    rise: 0.7476865451178585
    off_axis_deg: 5.170600677889179
    tremor: 0.06578295593611723
  label: up
  faults: []
- name: cylinder-up-11
  object:
    shape: cylinder
    mass: 0.37057614467043143
    friction: 1.4760662616669427
  sensor_noise: 0.8331640604281276
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.025734302911376
    onset: 0.5
    duration: 1.9200341705545316
    rise: 0.45252393634421967
    off_axis_deg: 15.556461333635522
    tremor: 0.06330216519310258
  label: up
  faults: []
- name: cylinder-up-12
  object:
    shape: cylinder
    mass: 0.3872658685356472
    friction: 1.242787786134056
  sensor_noise: 0.8488942897244414
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.082155997767183
    onset: 0.5
    duration: 1.4068867774409384
    rise: 0.37782683042458004
    off_axis_deg: 15.430863140683364
    tremor: 0.05316328835216843
  label: up
  faults: []
- name: cylinder-up-13
  object:
    shape: cylinder
    mass: 0.41729922646869394
    friction: 0.5603969679327391
  sensor_noise: 1.1875099033305923
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.7206855319230274
    onset: 0.5
    duration: 1.8069951446639918
    rise: 0.3284136003488707
    off_axis_deg: 11.027497808359975
    tremor: 0.050087707758240355
  label: up
  faults: []
- name: cylinder-up-14
  object:
    shape: cylinder
    mass: 0.39844508170827064
    friction: 0.5347694227531874
  sensor_noise: 0.5259220893292078
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.627444837527421
    onset: 0.5
    duration: 1.5758369275852668
    rise: 0.5346944747313553
    off_axis_deg: 4.065532784263444
    tremor: 0.029997172765062398
  label: up
  faults: []
- name: cylinder-up-15
  object:
    shape: cylinder
    mass: 0.33498962241252384
    friction: 1.4788495036437883
  sensor_noise: 1.5549049252732616
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.640652779014047
    onset: 0.5
    duration: 1.5556815357549314
    rise: 0.6875297173623143
    off_axis_deg: 3.6200144827595615
    tremor: 0.011734782546511929
  label: up
  faults: []
- name: cylinder-down-0
  object:
    shape: cylinder
    mass: 0.10137358621954089
    friction: 1.0134483483834296
  sensor_noise: 0.5352534938991338
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1961022671423325
    onset: 0.5
    duration: 1.698974740542916
    rise: 0.7624062468617128
    off_axis_deg: 13.684070923242604
    tremor: 0.009286822539424665
  label: down
  faults: []
- name: cylinder-down-1
  object:
    shape: cylinder
    mass: 0.45844519284362517
    friction: 0.969706040729324
  sensor_noise: 1.0427002391710118
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.288196837721797
    onset: 0.5
    duration: 1.5938136173391948
    rise: 0.5454112732852888
    off_axis_deg: 1.385974252708042
    tremor: 0.008188061027690737
  label: down
  faults: []
- name: cylinder-down-2
  object:
    shape: cylinder
    mass: 0.2856604847913097
    friction: 0.8953740249241053
  sensor_noise: 1.8551924046202957
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.139615837131465
    onset: 0.5
    duration: 1.1476523601123234
    rise: 0.22876769965120647
    off_axis_deg: 6.275487817019165
    tremor: 0.06443221628186116
  label: down
  faults: []
- name: cylinder-down-3
  object:
    shape: cylinder
    mass: 0.42311092668369904
    friction: 1.3994897202067276
  sensor_noise: 1.1323611551548973
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.071946494878193
    onset: 0.5
    duration: 1.6341867520577091
    rise: 0.7732306801873932
    off_axis_deg: 2.481430318524087
    tremor: 0.027345050292582353
  label: down
  faults: []
- name: cylinder-down-4
  object:
    shape: cylinder
    mass: 0.25688117000932326
    friction: 0.7098107771878311
  sensor_noise: 1.1012009867127803
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3614819158730107
    onset: 0.5
    duration: 2.042151853198141
    rise: 0.7631722279245767
    off_axis_deg: 12.11553950742987
    tremor: 0.07338635467837615
  label: down
  faults: []
- name: cylinder-down-5
  object:
    shape: cylinder
    mass: 0.17393317852612195
    friction: 1.2959721107059605
  sensor_noise: 1.53543479980583
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.1831598297846706
    onset: 0.5
    duration: 1.292299253448501
    rise: 0.3350258101637309
    off_axis_deg: 17.180402240985643
    tremor: 0.05414077573322192
  label: down
  faults: []
- name: cylinder-down-6
  object:
    shape: cylinder
    mass: 0.08498277764776319
    friction: 0.7391243919296185
  sensor_noise: 1.6801661159916073
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0764023877679239
    onset: 0.5
    duration: 1.4204374680753853
    rise: 0.494588866973407
    off_axis_deg: 19.275210909676744
    tremor: 0.05496325946331781
  label: down
  faults: []
- name: cylinder-down-7
  object:
    shape: cylinder
    mass: 0.46462144713509357
    friction: 0.9455907816667481
  sensor_noise: 1.289034581498067
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.2919633576246308
    onset: 0.5
    duration: 2.024143168255346
    rise: 0.7752378564360718
    off_axis_deg: 15.002354514117048
    tremor: 0.04119501142827306
  label: down
  faults: []
- name: cylinder-down-8
  object:
    shape: cylinder
    mass: 0.10293067404819445
    friction: 0.8429175839672848
  sensor_noise: 0.5149126339991988
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.009032417799851
    onset: 0.5
    duration: 1.6310219435951776
    rise: 0.6604580435414367
    off_axis_deg: 2.2368069014111103
    tremor: 0.06290811050170017
  label: down
  faults: []
- name: cylinder-down-9
  object:
    shape: cylinder
    mass: 0.3771274852566762
    friction: 1.2432989366905005
  sensor_noise: 1.285732208634045
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.0083267387528827
    onset: 0.5
    duration: 1.5387669993884456
    rise: 0.32293202792618514
    off_axis_deg: 14.44896960738907
    tremor: 0.018938880990292065
  label: down
  faults: []
- name: cylinder-down-10
  object:
    shape: cylinder
    mass: 0.16347033386652948
    friction: 1.1629261422276282
  sensor_noise: 1.547744690190375
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.7266334659856226
    onset: 0.5
    duration: 1.7652297338162086
    rise: 0.529865747219278
    off_axis_deg: 16.58875701047328
    tremor: 0.011932019079383904
  label: down
  faults: []
- name: cylinder-down-11
  object:
    shape: cylinder
    mass: 0.41919832870295837
    friction: 0.615290545992663
  sensor_noise: 1.3206817161075202
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.9136179500080908
    onset: 0.5
    duration: 1.7404165580206448
    rise: 0.33635368432918794
    off_axis_deg: 9.461426349401009
    tremor: 0.0684336288375017
  label: down
  faults: []
- name: cylinder-down-12
  object:
    shape: cylinder
    mass: 0.2901133900820353
    friction: 1.049203529288591
  sensor_noise: 1.3089216693693184
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.228624434283306
    onset: 0.5
    duration: 2.1715684323266435
    rise: 0.7443897411064013
    off_axis_deg: 17.5515954773627
    tremor: 0.07339162913394594
  label: down
  faults: []
- name: cylinder-down-13
  object:
    shape: cylinder
    mass: 0.2165989774709718
    friction: 0.8854870008766534
  sensor_noise: 0.9772021333669219
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0971783072564905
    onset: 0.5
    duration: 1.4727496086345306
    rise: 0.265506713346748
    off_axis_deg: 7.3537134544324
    tremor: 0.024030075953154508
  label: down
  faults: []
- name: cylinder-down-14
  object:
    shape: cylinder
    mass: 0.06619024603297455
    friction: 1.4913127414104745
  sensor_noise: 1.1469945169300697
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.7174407987849145
    onset: 0.5
    duration: 1.2383768247895155
    rise: 0.28904552185706744
    off_axis_deg: 16.466726147862097
    tremor: 0.014747507271087753
  label: down
  faults: []
- name: cylinder-down-15
  object:
    shape: cylinder
    mass: 0.27477435578202347
    friction: 1.3065465345608982
  sensor_noise: 1.377275476492552
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.2721174291820163
    onset: 0.5
    duration: 1.7965494298215392
    rise: 0.55385144269177
    off_axis_deg: 19.892816896867437
    tremor: 0.06344132232737176
  label: down
  faults: []
- name: cylinder-joint_grasp-0
  object:
    shape: cylinder
    mass: 0.38123237230311224
    friction: 1.015787509963729
  sensor_noise: 1.9679416972061445
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3049821054014743
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0886030611437715
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-1
  object:
    shape: cylinder
    mass: 0.458101112369053
    friction: 0.5631500218685538
  sensor_noise: 1.9441266764379543
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.11301731144528367
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09727292570636359
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-2
  object:
    shape: cylinder
    mass: 0.1492832076468484
    friction: 0.6245836198918556
  sensor_noise: 1.8604096195983533
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.13733977713324302
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03394756430710489
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-3
  object:
    shape: cylinder
    mass: 0.4780403761062616
    friction: 1.0732056905425098
  sensor_noise: 1.9005945380673146
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.49764142129337097
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.038141867458765605
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-4
  object:
    shape: cylinder
    mass: 0.3226960812229869
    friction: 1.1737714768117349
  sensor_noise: 1.8286335353763339
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.472068730831665
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03307853059352801
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-5
  object:
    shape: cylinder
    mass: 0.257522681536385
    friction: 1.3167162068855374
  sensor_noise: 0.6812723568910215
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17913023183163373
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07584579645813855
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-6
  object:
    shape: cylinder
    mass: 0.4073011098823064
    friction: 0.7283981698752124
  sensor_noise: 0.6243542994430429
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19236582038205868
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.056524076514314056
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-7
  object:
    shape: cylinder
    mass: 0.07775411634468626
    friction: 0.6620013932400043
  sensor_noise: 0.5592614936112426
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.10018057235745058
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04583822007822516
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-8
  object:
    shape: cylinder
    mass: 0.3743657774310025
    friction: 0.7139518600561582
  sensor_noise: 0.5172768951667911
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22422356268932245
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02174312240817205
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-9
  object:
    shape: cylinder
    mass: 0.12042690923183842
    friction: 1.238177854070798
  sensor_noise: 0.877764188345521
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.35740212847199626
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04982191314007341
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-10
  object:
    shape: cylinder
    mass: 0.07464441723600718
    friction: 1.1590834867603044
  sensor_noise: 1.3350243180605275
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.11655719274376342
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07666967122148573
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-11
  object:
    shape: cylinder
    mass: 0.35006688101179967
    friction: 0.9003879824459441
  sensor_noise: 1.5135564484422437
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.26232279940598613
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05794821088246144
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-12
  object:
    shape: cylinder
    mass: 0.07760313371880637
    friction: 1.244164629067137
  sensor_noise: 1.9994538365810435
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1346284856603519
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.056313410169653966
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-13
  object:
    shape: cylinder
    mass: 0.07460239963870913
    friction: 0.7755839555129161
  sensor_noise: 0.9034636595534844
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.33494578897595334
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09329622423198701
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-14
  object:
    shape: cylinder
    mass: 0.13161156667699456
    friction: 0.6604006742256929
  sensor_noise: 1.1333110956775254
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28503370186588645
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07047069991245757
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-15
  object:
    shape: cylinder
    mass: 0.4088859623866337
    friction: 0.6423546349061385
  sensor_noise: 0.9844808488096402
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.33959983593265514
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04558388142532606
  label: joint_grasp
  faults: []
- name: cylinder-twist-0
  object:
    shape: cylinder
    mass: 0.329598242100707
    friction: 0.5083139582757726
  sensor_noise: 1.949402136974334
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.027698879946797546
    onset: 0.5
    duration: 1.5070992556298948
    rise: 0.4982075066422599
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-1
  object:
    shape: cylinder
    mass: 0.21546572820813475
    friction: 0.9555201810023235
  sensor_noise: 1.1593379265110162
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.030146486576215027
    onset: 0.5
    duration: 1.0745798283063122
    rise: 0.3501090069493406
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-2
  object:
    shape: cylinder
    mass: 0.4751203302486705
    friction: 1.3682193553582116
  sensor_noise: 1.369663871814209
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.020236967270523532
    onset: 0.5
    duration: 1.3358393439726621
    rise: 0.20926993185689038
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-3
  object:
    shape: cylinder
    mass: 0.45788562112927456
    friction: 1.2289376868448643
  sensor_noise: 0.9533679560956287
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.030518144871578015
    onset: 0.5
    duration: 1.1966208118486719
    rise: 0.30867277954939415
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-4
  object:
    shape: cylinder
    mass: 0.12218078381871533
    friction: 1.102513270421601
  sensor_noise: 1.6164112667272836
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03131708390748312
    onset: 0.5
    duration: 1.1764567481199817
    rise: 0.2064293205800309
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-5
  object:
    shape: cylinder
    mass: 0.39419151305374506
    friction: 0.6733303676611598
  sensor_noise: 1.7129443121536996
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.019240602686630467
    onset: 0.5
    duration: 1.1119610892304066
    rise: 0.2830294526754533
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-6
  object:
    shape: cylinder
    mass: 0.3166435848884347
    friction: 1.0597313818272474
  sensor_noise: 1.4613654479844893
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.026981478895687694
    onset: 0.5
    duration: 1.3910859466532077
    rise: 0.4378345460416041
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-7
  object:
    shape: cylinder
    mass: 0.20819862132053957
    friction: 0.9929120623659082
  sensor_noise: 0.781434343037289
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03270952017101788
    onset: 0.5
    duration: 1.2930513057490232
    rise: 0.22785791875604888
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-8
  object:
    shape: cylinder
    mass: 0.128991660027918
    friction: 1.2851696921542304
  sensor_noise: 1.4655943218534775
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.019802561461928776
    onset: 0.5
    duration: 1.7007347901464644
    rise: 0.5347084784436731
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-9
  object:
    shape: cylinder
    mass: 0.14688418686007967
    friction: 1.2839829045468898
  sensor_noise: 1.6038183381064857
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.023847426668759115
    onset: 0.5
    duration: 1.029910951202839
    rise: 0.3258229657929043
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-10
  object:
    shape: cylinder
    mass: 0.49969193961994873
    friction: 0.6326102312370439
  sensor_noise: 1.285650653744058
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.024593846282780607
    onset: 0.5
    duration: 1.2694048234455906
    rise: 0.3529301375188517
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-11
  object:
    shape: cylinder
    mass: 0.2965594761778572
    friction: 0.6695324788728843
  sensor_noise: 1.8624787674451981
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.014627962443673398
    onset: 0.5
    duration: 0.82802795894953
    rise: 0.21354820199377722
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-12
  object:
    shape: cylinder
    mass: 0.10330531529006465
    friction: 0.9673098031836507
  sensor_noise: 1.8165260183875978
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.021763349378849037
    onset: 0.5
    duration: 1.734485833108961
    rise: 0.5713630311171569
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-13
  object:
    shape: cylinder
    mass: 0.0672868509112007
    friction: 1.218313522981954
  sensor_noise: 1.1669165639324448
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.022643362292246266
    onset: 0.5
    duration: 1.0682337631224146
    rise: 0.22594186337635805
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-14
  object:
    shape: cylinder
    mass: 0.4695743898394318
    friction: 0.7633122477323662
  sensor_noise: 1.7637761464610116
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.033118289138997926
    onset: 0.5
    duration: 0.9730159488164781
    rise: 0.25979596682225126
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-15
  object:
    shape: cylinder
    mass: 0.17392677784406696
    friction: 1.105034310750769
  sensor_noise: 1.4107466395722572
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03504772857572077
    onset: 0.5
    duration: 1.3969777278515565
    rise: 0.4450581015746401
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-bump-0
  object:
    shape: cylinder
    mass: 0.17283908222823147
    friction: 1.0975058994433615
  sensor_noise: 1.947632592333628
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 3.429551091927007
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-1
  object:
    shape: cylinder
    mass: 0.49655316173595687
    friction: 1.128942208068065
  sensor_noise: 1.6348853725291508
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.114025449411715
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-2
  object:
    shape: cylinder
    mass: 0.41061503474123584
    friction: 1.309053606805799
  sensor_noise: 1.2783201258674008
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.528935095386072
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-3
  object:
    shape: cylinder
    mass: 0.25517972006098694
    friction: 0.786077282057394
  sensor_noise: 1.3926328008224498
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.8884884623347595
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-4
  object:
    shape: cylinder
    mass: 0.34872787680210404
    friction: 0.9924218948028327
  sensor_noise: 1.5364399276385896
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 7.86296179927704
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-5
  object:
    shape: cylinder
    mass: 0.2942246437508548
    friction: 0.7043395479129658
  sensor_noise: 1.331535274975791
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.641725181519388
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-6
  object:
    shape: cylinder
    mass: 0.45990133166861047
    friction: 1.0020702165690605
  sensor_noise: 1.8534108206881115
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.020853285262026
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-7
  object:
    shape: cylinder
    mass: 0.12358390414967557
    friction: 1.3651350723785243
  sensor_noise: 1.1153954859219881
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.111042121018306
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-8
  object:
    shape: cylinder
    mass: 0.15715617954130773
    friction: 0.6482585510946053
  sensor_noise: 1.9547171475084633
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.12052367512931
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-9
  object:
    shape: cylinder
    mass: 0.3883920923847509
    friction: 1.1174011184398562
  sensor_noise: 1.8890365626742223
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.105183829109031
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-10
  object:
    shape: cylinder
    mass: 0.2213559013411231
    friction: 0.6574415950676036
  sensor_noise: 1.7361063462935513
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.650682597768531
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-11
  object:
    shape: cylinder
    mass: 0.43526589984078035
    friction: 0.9880756831831441
  sensor_noise: 1.5535259136902577
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.948142036598934
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-12
  object:
    shape: cylinder
    mass: 0.05907960033921332
    friction: 1.4639123678028745
  sensor_noise: 0.6402460849162563
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.435848949017242
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-13
  object:
    shape: cylinder
    mass: 0.09135977011834032
    friction: 1.3229494449113122
  sensor_noise: 1.8333981243877846
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.674504317043494
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-14
  object:
    shape: cylinder
    mass: 0.19507842577406803
    friction: 0.9836589918349026
  sensor_noise: 1.0403215309808123
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.53314278035054
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-15
  object:
    shape: cylinder
    mass: 0.24674905372005662
    friction: 0.7038477647183695
  sensor_noise: 1.7853410849023335
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.221114156069039
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-insist-0
  object:
    shape: cylinder
    mass: 0.4980393553900914
    friction: 0.9580214499160032
  sensor_noise: 1.059495027508895
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.491074707617869
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.2765593126770836
    tremor: 0.04961871329692289
    rate: 6.785745776713701
  label: back
  faults: []
- name: cylinder-insist-1
  object:
    shape: cylinder
    mass: 0.4932497626141416
    friction: 0.9656572430443416
  sensor_noise: 1.1463325651377732
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.857896381889255
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.490098396280523
    tremor: 0.05096727826629095
    rate: 7.3125003385380865
  label: back
  faults: []
- name: cylinder-insist-2
  object:
    shape: cylinder
    mass: 0.27638674715689204
    friction: 0.590797081468969
  sensor_noise: 1.255210879643334
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.202604498952052
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.4707077663278
    tremor: 0.038777846588545606
    rate: 2.496876251037806
  label: back
  faults: []
- name: cylinder-insist-3
  object:
    shape: cylinder
    mass: 0.3727637887306248
    friction: 1.3234825484733332
  sensor_noise: 1.4957026734534655
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.111635508570982
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.7203016754403802
    tremor: 0.0158611462569188
    rate: 6.8467188322470385
  label: back
  faults: []
- name: cylinder-insist-4
  object:
    shape: cylinder
    mass: 0.1649202138057776
    friction: 1.0556266234422544
  sensor_noise: 0.5042642316453358
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.065715076581209
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.183379657920238
    tremor: 0.025639792633001316
    rate: 8.204987876063647
  label: back
  faults: []
- name: cylinder-insist-5
  object:
    shape: cylinder
    mass: 0.44596403782818556
    friction: 0.8647362703244829
  sensor_noise: 1.0072880230098047
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.153173817742059
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.039815960061956
    tremor: 0.017070970717349646
    rate: 2.458849644545877
  label: back
  faults: []
- name: cylinder-insist-6
  object:
    shape: cylinder
    mass: 0.18274810571574673
    friction: 1.4704911525871802
  sensor_noise: 0.5901688993386565
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.004146628496757
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.776392644471297
    tremor: 0.03442535613799433
    rate: 8.328088983667797
  label: back
  faults: []
- name: cylinder-insist-7
  object:
    shape: cylinder
    mass: 0.4842213676520514
    friction: 1.1291000567125464
  sensor_noise: 1.9184123028574391
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.572464648937663
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.58452366658854
    tremor: 0.03990333199923231
    rate: 5.685463227499946
  label: back
  faults: []
- name: cylinder-insist-8
  object:
    shape: cylinder
    mass: 0.06573217622070887
    friction: 1.2439750119716786
  sensor_noise: 1.3280850824884411
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.88757157697782
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.12179151034579894
    tremor: 0.06515798377024322
    rate: 3.560630578705833
  label: back
  faults: []
- name: cylinder-insist-9
  object:
    shape: cylinder
    mass: 0.3295835131470509
    friction: 0.7227832800173327
  sensor_noise: 1.8662080686248679
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.991672377065457
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.512326026538222
    tremor: 0.008025633244263189
    rate: 8.645027066315391
  label: back
  faults: []
- name: cylinder-insist-10
  object:
    shape: cylinder
    mass: 0.4259369805784604
    friction: 1.4750438155409804
  sensor_noise: 0.5968595009867379
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.063280042254505
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.2678345442758707
    tremor: 0.00683378803144425
    rate: 6.0453211984174695
  label: back
  faults: []
- name: cylinder-insist-11
  object:
    shape: cylinder
    mass: 0.4620695781041364
    friction: 1.1119282648797952
  sensor_noise: 1.460799017485177
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.492401813153878
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.021231727157339
    tremor: 0.038396599889772585
    rate: 6.792372622660688
  label: back
  faults: []
- name: cylinder-insist-12
  object:
    shape: cylinder
    mass: 0.23872289923927087
    friction: 1.2393526610113135
  sensor_noise: 0.9650203726784383
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.357026511132501
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.21456258503365
    tremor: 0.01342671411567312
    rate: 9.91858957032149
  label: back
  faults: []
- name: cylinder-insist-13
  object:
    shape: cylinder
    mass: 0.42324101986813906
    friction: 0.5710142979871988
  sensor_noise: 1.4228766231384848
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.323096378043663
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.2476127307345095
    tremor: 0.05619287239153989
    rate: 2.7304810168467863
  label: back
  faults: []
- name: cylinder-insist-14
  object:
    shape: cylinder
    mass: 0.2564059752864668
    friction: 1.2400664913282875
  sensor_noise: 1.757350388216592
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.872014770773838
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.043162130218462
    tremor: 0.057870846706866576
    rate: 7.441306669297009
  label: back
  faults: []
- name: cylinder-insist-15
  object:
    shape: cylinder
    mass: 0.4305483813334261
    friction: 0.6256602764746382
  sensor_noise: 1.6179001095491123
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.743827763998374
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.113754541475544
    tremor: 0.03516329354776539
    rate: 9.228240185188046
  label: back
  faults: []
- name: cylinder-approach-0
  object:
    shape: cylinder
    mass: 0.3137793676227467
    friction: 1.1360475207657548
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7455997547661023
    displacement:
    - 0.22372536514899066
    - -0.22051310739548402
    - 0.1783926077861644
    turn_deg:
    - -11.906835151732256
    - -4.2607265169757005
    - 10.78471220460716
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.129423647220281
    onset: 1.8611886200700454
    duration: 1.3093239080390215
    rise: 0.3257133558589735
    off_axis_deg: 5.20450643810875
    tremor: 0.02449077605174004
  label: approach
  faults: []
- name: cylinder-approach-1
  object:
    shape: cylinder
    mass: 0.4654644866138689
    friction: 0.5554154808357762
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1885799734695839
    displacement:
    - -0.5044736595688679
    - 0.2572326707240671
    - -0.10337862955142994
    turn_deg:
    - -0.14100275953379712
    - -1.9310660350554625
    - -0.2870385154398605
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.1005181108071085
    onset: 2.2537708073635567
    duration: 2.000638591354595
    rise: 0.6346486035559371
    off_axis_deg: 18.904470022372777
    tremor: 0.05879647101439865
  label: approach
  faults: []
- name: cylinder-approach-2
  object:
    shape: cylinder
    mass: 0.3324890624638916
    friction: 0.569392680309544
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7164105895759907
    displacement:
    - -0.018725614234423375
    - -0.09625179226381045
    - 0.337812055563468
    turn_deg:
    - -6.407501601621506
    - 1.667278934558228
    - -85.56508811561528
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.173785454854471
    onset: 1.7282264318559968
    duration: 1.3225867316360587
    rise: 0.20939788415124116
    off_axis_deg: 12.273673063536322
    tremor: 0.06702103442322162
  label: approach
  faults: []
- name: cylinder-approach-3
  object:
    shape: cylinder
    mass: 0.2764423096915477
    friction: 1.1473371545267441
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9352630867831405
    displacement:
    - -0.26244930004539746
    - 0.33360093169958266
    - -0.31451171773638775
    turn_deg:
    - 13.580963736426153
    - -3.2916516349359197
    - 51.960636416424364
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8486992277883796
    onset: 1.9597432701374085
    duration: 1.8648093399791619
    rise: 0.6786748832391024
    off_axis_deg: 12.588282028420554
    tremor: 0.04271373843929625
  label: approach
  faults: []
- name: cylinder-approach-4
  object:
    shape: cylinder
    mass: 0.45091028428926166
    friction: 0.5673949114581284
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0872752936619596
    displacement:
    - -0.4243078631993874
    - -0.07032866259532025
    - -0.2753717364100244
    turn_deg:
    - -0.5914259181949746
    - 1.3200720302405469
    - -16.182738315314282
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3951318249000746
    onset: 1.9702784482140112
    duration: 1.3416043245949765
    rise: 0.25120168722284714
    off_axis_deg: 9.592930043284786
    tremor: 0.0017859036856066092
  label: approach
  faults: []
- name: cylinder-approach-5
  object:
    shape: cylinder
    mass: 0.4164306109801005
    friction: 1.2007129590989274
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8363660084705591
    displacement:
    - -0.16444334000813218
    - 0.37996115697150756
    - 0.16870662916780851
    turn_deg:
    - 7.200042139492926
    - -4.26835391924257
    - 43.36222539842623
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1697201182486374
    onset: 2.0329529692387984
    duration: 1.3692326762819294
    rise: 0.564359424831053
    off_axis_deg: 5.902989144537399
    tremor: 0.04043387332762846
  label: approach
  faults: []
- name: cylinder-approach-6
  object:
    shape: cylinder
    mass: 0.1386350749770634
    friction: 0.9844683759630454
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8284200041120278
    displacement:
    - 0.2023504654574927
    - -0.09605006002962702
    - 0.049023392142333325
    turn_deg:
    - -2.0278568895557147
    - -5.124866643390186
    - -4.019929508303974
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.4324788794573178
    duration: 1.7863810974657999
    rise: 0.3972695277919288
    off_axis_deg: 0.9332927801323465
    tremor: 0.016285234424883825
  label: approach
  faults: []
- name: cylinder-approach-7
  object:
    shape: cylinder
    mass: 0.41948679958192264
    friction: 1.2259331807057656
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0759771428516922
    displacement:
    - 0.022763923479985872
    - -0.5207649328448793
    - 0.20983262604616434
    turn_deg:
    - -0.634862529069113
    - -1.5576715149489564
    - -47.43235790549115
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0878952879104054
    onset: 1.976312736071622
    duration: 1.5293878843680464
    rise: 0.6807776207986984
    off_axis_deg: 4.594879699272694
    tremor: 0.07035731435025717
  label: approach
  faults: []
- name: cylinder-approach-8
  object:
    shape: cylinder
    mass: 0.23031042894893294
    friction: 0.7369046444928141
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0577892322941482
    displacement:
    - 0.1282726078824301
    - -0.35330249362226535
    - 0.15146310832382945
    turn_deg:
    - 10.810345314646138
    - -2.1274175162006346
    - 13.901720384636363
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.89888679554599
    onset: 2.3397840246959802
    duration: 1.912141906298554
    rise: 0.4385403927538595
    off_axis_deg: 6.531126489720043
    tremor: 0.05953171844754292
  label: approach
  faults: []
- name: cylinder-approach-9
  object:
    shape: cylinder
    mass: 0.25298438923886113
    friction: 1.267474441953786
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1274032108540724
    displacement:
    - -0.22603512376680626
    - 0.09766806448804045
    - -0.41621518079353137
    turn_deg:
    - 12.853047598714324
    - 14.510390546633278
    - 29.525355198220552
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.76843184479679
    onset: 1.8563111505137289
    duration: 1.5779806584940483
    rise: 0.28652579495610697
    off_axis_deg: 8.424316558945748
    tremor: 0.03991951571655779
  label: approach
  faults: []
- name: cylinder-approach-10
  object:
    shape: cylinder
    mass: 0.4634612628292047
    friction: 0.7492912577477634
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0379523163717872
    displacement:
    - 0.4092050190252313
    - -0.14666286893113875
    - 0.15181448412917145
    turn_deg:
    - -4.549915442657652
    - 1.3991747124127882
    - -9.093014553563506
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.4074499614067286
    duration: 1.9952490413731243
    rise: 0.776988227684037
    off_axis_deg: 16.847155384643028
    tremor: 0.0671859264148318
  label: approach
  faults: []
- name: cylinder-approach-11
  object:
    shape: cylinder
    mass: 0.4987688813246071
    friction: 0.6367032783478898
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.171688227826775
    displacement:
    - 0.18739484139537496
    - 0.0891718655673259
    - 0.5345068508469251
    turn_deg:
    - 2.2862057581716915
    - -2.5455064296823
    - -36.82431134657843
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.3302175878872564
    duration: 1.739401769935013
    rise: 0.45877622970225385
    off_axis_deg: 12.217466098721545
    tremor: 0.013423554036779972
  label: approach
  faults: []
- name: cylinder-approach-12
  object:
    shape: cylinder
    mass: 0.3213068879208288
    friction: 0.5364677001177963
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6722077966857877
    displacement:
    - -0.0572072706424684
    - 0.15323104604311133
    - -0.21136694800386607
    turn_deg:
    - -17.07296374701308
    - -14.372241380042205
    - -44.033771275153505
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.1664260599492686
    duration: 1.3144156440873467
    rise: 0.23189701129532442
    off_axis_deg: 12.185813147260392
    tremor: 0.022398253601443745
  label: approach
  faults: []
- name: cylinder-approach-13
  object:
    shape: cylinder
    mass: 0.29164968580515593
    friction: 0.8011546734656405
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1127993110610623
    displacement:
    - -0.33553640169119353
    - 0.433451226870102
    - -0.08454957391239393
    turn_deg:
    - -0.14902250690494068
    - -1.0298855926481327
    - -78.52789257629291
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8500440908896203
    duration: 1.8310604337898901
    rise: 0.35333429305691566
    off_axis_deg: 4.599211187054413
    tremor: 0.0018807540730215245
  label: approach
  faults: []
- name: cylinder-approach-14
  object:
    shape: cylinder
    mass: 0.0580221683652395
    friction: 0.8531946582758443
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8587235413491169
    displacement:
    - -0.2626803765587733
    - 0.011884173084538003
    - -0.3370372408637498
    turn_deg:
    - -26.96643849696083
    - -1.35890757883411
    - 88.15757040997502
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.683869005263731
    onset: 1.6911192532979915
    duration: 1.3690220954788361
    rise: 0.4387306911182037
    off_axis_deg: 17.690518581924465
    tremor: 0.07213005420005573
  label: approach
  faults: []
- name: cylinder-approach-15
  object:
    shape: cylinder
    mass: 0.15232238664258502
    friction: 1.404146929323303
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7005023597288431
    displacement:
    - -0.10652981309835007
    - 0.19551939609269164
    - 0.2558050188870353
    turn_deg:
    - 12.198839042153573
    - -3.5368240822955497
    - -14.108312858033443
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.2405593547116345
    onset: 1.9983863750159057
    duration: 1.3546851084834006
    rise: 0.48100474849628844
    off_axis_deg: 3.8072804557378803
    tremor: 0.023274633316771036
  label: approach
  faults: []
- name: cylinder-sequence-front-up
  object:
    shape: cylinder
    mass: 0.3523650948536452
    friction: 0.670897240986846
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.989192099066677
    onset: 0.5
    duration: 1.4337995845570406
    rise: 0.4019327776229349
    off_axis_deg: 8.243148723091654
    tremor: 0.010057882878973077
  - kind: pull
    direction: up
    magnitude: 1.8822046548857094
    onset: 2.7337995845570404
    duration: 1.7088837101868788
    rise: 0.36572650458811373
    off_axis_deg: 19.610033879500833
    tremor: 0.05757805421319497
  - kind: pull
    direction: back
    magnitude: 2.331096473815567
    onset: 5.242683294743919
    duration: 1.632042498010228
    rise: 0.5900150396138312
    off_axis_deg: 0.5998030902289275
    tremor: 0.014904905585771084
  label: sequence
  faults: []
- name: cylinder-sequence-front-down
  object:
    shape: cylinder
    mass: 0.25491713208794947
    friction: 0.615957983910876
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5697806634418217
    onset: 0.5
    duration: 2.0763108085246653
    rise: 0.7985893595969245
    off_axis_deg: 14.340006990254237
    tremor: 0.0031568768617917
  - kind: pull
    direction: down
    magnitude: 2.856334616518555
    onset: 3.376310808524665
    duration: 1.9249020004804618
    rise: 0.5176472885831984
    off_axis_deg: 10.772756247045663
    tremor: 0.05740043079771708
  - kind: pull
    direction: back
    magnitude: 2.99537260741265
    onset: 6.101212809005127
    duration: 1.7094326476748407
    rise: 0.6415261092216584
    off_axis_deg: 15.348759710201033
    tremor: 0.06016601416895348
  label: sequence
  faults: []
- name: cylinder-sequence-front-twist
  object:
    shape: cylinder
    mass: 0.13893610721747834
    friction: 0.5015220945931704
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.634468335945215
    onset: 0.5
    duration: 1.9113807000883332
    rise: 0.7698293338647748
    off_axis_deg: 1.6195400496574197
    tremor: 0.06590701527548364
  - kind: torque
    axis: yaw
    magnitude: 0.012526577436429707
    onset: 3.211380700088333
    duration: 1.4129758199542728
    rise: 0.3401855589023858
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.2075852114069536
    onset: 5.424356520042606
    duration: 2.08775881315647
    rise: 0.7972352600575292
    off_axis_deg: 5.279057073972579
    tremor: 0.003917196100392531
  label: sequence
  faults: []
- name: cylinder-sequence-front-bump
  object:
    shape: cylinder
    mass: 0.23306818727394368
    friction: 1.0754672713727653
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.546160070685712
    onset: 0.5
    duration: 1.4417163341169774
    rise: 0.45493430483465463
    off_axis_deg: 6.673797966315751
    tremor: 0.02242346522333495
  - kind: impulse
    direction: front
    magnitude: 8.483933956111859
    onset: 2.7417163341169775
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.9644451142021873
    onset: 3.5617163341169773
    duration: 1.1070765652563694
    rise: 0.27062025376955
    off_axis_deg: 16.316222041390777
    tremor: 0.06894347337337499
  label: sequence
  faults: []
- name: cylinder-sequence-up-front
  object:
    shape: cylinder
    mass: 0.4833108275206005
    friction: 1.4827012686832715
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.945637966137786
    onset: 0.5
    duration: 1.6743467288776013
    rise: 0.6390517473806625
    off_axis_deg: 14.019658811650544
    tremor: 0.006225483460382782
  - kind: pull
    direction: front
    magnitude: 1.5445092096872992
    onset: 2.9743467288776015
    duration: 1.312514820939028
    rise: 0.3001435626850413
    off_axis_deg: 1.3648633241122465
    tremor: 0.03175997415308604
  - kind: pull
    direction: back
    magnitude: 2.4983773473269446
    onset: 5.086861549816629
    duration: 1.6245627913496914
    rise: 0.7273445988064959
    off_axis_deg: 1.864255785328881
    tremor: 0.004398668319006731
  label: sequence
  faults: []
- name: cylinder-sequence-up-down
  object:
    shape: cylinder
    mass: 0.11004266857008566
    friction: 1.3267818779316343
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.473484074299801
    onset: 0.5
    duration: 2.194903693704799
    rise: 0.7313244965281518
    off_axis_deg: 19.94700244702913
    tremor: 0.05807838840726208
  - kind: pull
    direction: down
    magnitude: 1.5782482820095192
    onset: 3.4949036937047993
    duration: 1.8433070146613029
    rise: 0.7556563318799725
    off_axis_deg: 8.859554684412526
    tremor: 0.03541764940526728
  - kind: pull
    direction: back
    magnitude: 2.706345715008849
    onset: 6.138210708366102
    duration: 1.6759134593071479
    rise: 0.7725058142009416
    off_axis_deg: 6.864133177894194
    tremor: 0.04069775341101706
  label: sequence
  faults: []
- name: cylinder-sequence-up-twist
  object:
    shape: cylinder
    mass: 0.47579940153674605
    friction: 0.6581479150503606
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.9682112039398407
    onset: 0.5
    duration: 1.456929117696131
    rise: 0.23135887682659062
    off_axis_deg: 7.951608902455554
    tremor: 0.06426531460850733
  - kind: torque
    axis: -roll
    magnitude: 0.01786053405993336
    onset: 2.756929117696131
    duration: 1.1574647245082073
    rise: 0.376214857582179
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.747362896634779
    onset: 4.7143938422043385
    duration: 1.4173082623108
    rise: 0.24783783146101557
    off_axis_deg: 11.216800151102536
    tremor: 0.07217533456344973
  label: sequence
  faults: []
- name: cylinder-sequence-up-bump
  object:
    shape: cylinder
    mass: 0.197452811766672
    friction: 1.369013490698364
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.306770608271071
    onset: 0.5
    duration: 1.474523014648232
    rise: 0.20105279245123767
    off_axis_deg: 15.267450788424295
    tremor: 0.023282973536852332
  - kind: impulse
    direction: up
    magnitude: 7.038616139562213
    onset: 2.7745230146482323
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.5945230146482325
    duration: 1.5123970929014876
    rise: 0.3317497347906304
    off_axis_deg: 7.824272793293359
    tremor: 0.02894527571297273
  label: sequence
  faults: []
- name: cylinder-sequence-down-front
  object:
    shape: cylinder
    mass: 0.2193907978304227
    friction: 0.7774181643359934
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.084327658069574
    onset: 0.5
    duration: 1.7606432286138385
    rise: 0.7465201136380815
    off_axis_deg: 4.8311019208718715
    tremor: 0.0059751868515632725
  - kind: pull
    direction: front
    magnitude: 2.145270207679733
    onset: 3.0606432286138388
    duration: 1.6640095775199657
    rise: 0.4054128813322889
    off_axis_deg: 12.771287065145629
    tremor: 0.03601696780697804
  - kind: pull
    direction: back
    magnitude: 4.64924587772944
    onset: 5.524652806133804
    duration: 1.5105863982085892
    rise: 0.6426746315624193
    off_axis_deg: 14.373137194226903
    tremor: 0.03134063437507725
  label: sequence
  faults: []
- name: cylinder-sequence-down-up
  object:
    shape: cylinder
    mass: 0.20288975193973618
    friction: 0.5641594831585071
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.860971168025811
    onset: 0.5
    duration: 1.584333723305005
    rise: 0.4210639614748061
    off_axis_deg: 2.415811990279235
    tremor: 0.03727497273347082
  - kind: pull
    direction: up
    magnitude: 2.428355123614756
    onset: 2.884333723305005
    duration: 1.8357472977353424
    rise: 0.5968763805614148
    off_axis_deg: 1.4132661174585026
    tremor: 0.016135791312110286
  - kind: pull
    direction: back
    magnitude: 2.9963417517494717
    onset: 5.5200810210403475
    duration: 1.5255191670197092
    rise: 0.358911033431098
    off_axis_deg: 6.02473751628918
    tremor: 0.046810342455010374
  label: sequence
  faults: []
- name: cylinder-sequence-down-twist
  object:
    shape: cylinder
    mass: 0.3984802690139438
    friction: 0.8639159665599088
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.892227143746757
    onset: 0.5
    duration: 1.7068249794065653
    rise: 0.6166325216955031
    off_axis_deg: 19.242692934140408
    tremor: 0.028778075154198647
  - kind: torque
    axis: yaw
    magnitude: 0.013161341482124835
    onset: 3.0068249794065656
    duration: 1.420417441018627
    rise: 0.4845226975073683
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.501948481156588
    onset: 5.227242420425193
    duration: 1.8759978095708707
    rise: 0.5489177637775335
    off_axis_deg: 15.521382078108786
    tremor: 0.0526453516878926
  label: sequence
  faults: []
- name: cylinder-sequence-down-bump
  object:
    shape: cylinder
    mass: 0.18835520578204745
    friction: 1.1368441369603084
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.48495078512463
    onset: 0.5
    duration: 1.7729872855824849
    rise: 0.533233710118143
    off_axis_deg: 14.652607204740388
    tremor: 0.02178616371614613
  - kind: impulse
    direction: back
    magnitude: 7.034799459952822
    onset: 3.072987285582485
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.8929872855824854
    duration: 2.184998111701037
    rise: 0.7496274202971085
    off_axis_deg: 9.35695215799492
    tremor: 0.02500768124085189
  label: sequence
  faults: []
- name: cylinder-sequence-twist-front
  object:
    shape: cylinder
    mass: 0.49115946919788306
    friction: 0.8069531163606535
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03793876140404411
    onset: 0.5
    duration: 1.0150412156525477
    rise: 0.2824529671342892
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.9313905527760795
    onset: 2.3150412156525477
    duration: 1.3952959371953124
    rise: 0.5707095956268756
    off_axis_deg: 8.43175028485751
    tremor: 0.0651024206737781
  - kind: pull
    direction: back
    magnitude: 3.6480414786155704
    onset: 4.51033715284786
    duration: 1.9686315674939854
    rise: 0.4905850135291519
    off_axis_deg: 16.75666539599883
    tremor: 0.07315770379177158
  label: sequence
  faults: []
- name: cylinder-sequence-twist-up
  object:
    shape: cylinder
    mass: 0.4453487622479773
    friction: 0.8453318076725965
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03225636018935581
    onset: 0.5
    duration: 1.0099100937073733
    rise: 0.3738933481795509
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.4485011893154263
    onset: 2.3099100937073733
    duration: 1.3183932791786563
    rise: 0.33131913553318637
    off_axis_deg: 9.908466050239307
    tremor: 0.07903380501374266
  - kind: pull
    direction: back
    magnitude: 2.288143080124648
    onset: 4.428303372886029
    duration: 2.1339728270592904
    rise: 0.6484993672409001
    off_axis_deg: 17.46226763098504
    tremor: 0.008374118885278144
  label: sequence
  faults: []
- name: cylinder-sequence-twist-down
  object:
    shape: cylinder
    mass: 0.4025326953761202
    friction: 1.0277658893412296
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.010974552008545023
    onset: 0.5
    duration: 1.1433180858798364
    rise: 0.4162109972448298
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.039454405630667
    onset: 2.4433180858798362
    duration: 1.7287778244908867
    rise: 0.2673765912015646
    off_axis_deg: 7.893222007352381
    tremor: 0.05999224915914836
  - kind: pull
    direction: back
    magnitude: 3.866818625338081
    onset: 4.972095910370723
    duration: 1.4426548565086863
    rise: 0.5782299360572385
    off_axis_deg: 1.01092233074084
    tremor: 0.022544627233681808
  label: sequence
  faults: []
- name: cylinder-sequence-twist-bump
  object:
    shape: cylinder
    mass: 0.27783995699047337
    friction: 1.25673548773674
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03115185051814951
    onset: 0.5
    duration: 1.5344925366883801
    rise: 0.435840407436919
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: left
    magnitude: 9.486163791705042
    onset: 2.83449253668838
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.519954560050451
    onset: 3.6544925366883803
    duration: 1.6070316126993844
    rise: 0.7449218103262609
    off_axis_deg: 4.18539789304162
    tremor: 0.059097692295451774
  label: sequence
  faults: []
- name: cylinder-sequence-bump-front
  object:
    shape: cylinder
    mass: 0.4324177264714274
    friction: 0.5581087434714933
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 9.058154494027118
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.390949215343986
    onset: 1.32
    duration: 1.6571447164428865
    rise: 0.28355249250598336
    off_axis_deg: 3.8620700906648
    tremor: 0.022062672872807915
  - kind: pull
    direction: back
    magnitude: 4.5303407171008
    onset: 3.777144716442886
    duration: 1.652962617797555
    rise: 0.6724228344598564
    off_axis_deg: 0.7188690662754604
    tremor: 0.0007616428100298301
  label: sequence
  faults: []
- name: cylinder-sequence-bump-up
  object:
    shape: cylinder
    mass: 0.2099942384956539
    friction: 1.3167208460451032
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.4655581503880555
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.474286246002801
    onset: 1.32
    duration: 1.2086029129352298
    rise: 0.40698505831247783
    off_axis_deg: 17.373185389562018
    tremor: 0.02547594826418223
  - kind: pull
    direction: back
    magnitude: 4.666512109641896
    onset: 3.3286029129352297
    duration: 1.2728432104443728
    rise: 0.24017218412527083
    off_axis_deg: 11.530749209627265
    tremor: 0.02813659183957447
  label: sequence
  faults: []
- name: cylinder-sequence-bump-down
  object:
    shape: cylinder
    mass: 0.15586196820023682
    friction: 0.5922310927009835
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.707996529817275
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.3352615537437944
    onset: 1.32
    duration: 1.5812352824252018
    rise: 0.2807727146757547
    off_axis_deg: 15.15714650788588
    tremor: 0.020914332433778313
  - kind: pull
    direction: back
    magnitude: 3.5556604948467965
    onset: 3.701235282425202
    duration: 1.5796777548983156
    rise: 0.39990484587072306
    off_axis_deg: 14.150154128187902
    tremor: 0.0008141993841809114
  label: sequence
  faults: []
- name: cylinder-sequence-bump-twist
  object:
    shape: cylinder
    mass: 0.4865667873536547
    friction: 0.6095358969294689
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.817169303629983
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: yaw
    magnitude: 0.015036011100768139
    onset: 1.32
    duration: 1.5321957893439544
    rise: 0.4809798184203359
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.387281439090504
    onset: 3.6521957893439545
    duration: 1.7857450508904662
    rise: 0.6629029456570186
    off_axis_deg: 0.1994746357559829
    tremor: 0.02890780110801795
  label: sequence
  faults: []
- name: octagonal_prism-back-0
  object:
    shape: octagonal_prism
    mass: 0.27648474785216254
    friction: 1.3751788355900367
  sensor_noise: 1.7084910039740517
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7398807496447635
    onset: 0.5
    duration: 1.8097091002015269
    rise: 0.5520099183226596
    off_axis_deg: 11.36890171892498
    tremor: 0.022180038929322538
  label: back
  faults: []
- name: octagonal_prism-back-1
  object:
    shape: octagonal_prism
    mass: 0.34652231529920025
    friction: 0.6633876323400337
  sensor_noise: 1.2406777138444616
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.2834432122774215
    onset: 0.5
    duration: 1.8404010272228206
    rise: 0.3789549225261031
    off_axis_deg: 18.93763983931019
    tremor: 0.018558576071257677
  label: back
  faults: []
- name: octagonal_prism-back-2
  object:
    shape: octagonal_prism
    mass: 0.2793145252133984
    friction: 0.7128884204218426
  sensor_noise: 1.3809371681179183
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.295773534550365
    onset: 0.5
    duration: 1.2568124154174993
    rise: 0.4059641701760226
    off_axis_deg: 16.188448012095385
    tremor: 0.05570817834261826
  label: back
  faults: []
- name: octagonal_prism-back-3
  object:
    shape: octagonal_prism
    mass: 0.3473109311375091
    friction: 1.106695081490615
  sensor_noise: 1.4482561504802423
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.548047034514268
    onset: 0.5
    duration: 1.452220774646523
    rise: 0.23691696015300595
    off_axis_deg: 8.84772694313704
    tremor: 0.05157359140724397
  label: back
  faults: []
- name: octagonal_prism-back-4
  object:
    shape: octagonal_prism
    mass: 0.3234905505262958
    friction: 0.9806051217936448
  sensor_noise: 0.9430506403131377
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.3377563875265603
    onset: 0.5
    duration: 1.7943445121645802
    rise: 0.6179400534262999
    off_axis_deg: 8.951700647798312
    tremor: 0.07016229947947956
  label: back
  faults: []
- name: octagonal_prism-back-5
  object:
    shape: octagonal_prism
    mass: 0.18796968625548394
    friction: 0.6768172557272807
  sensor_noise: 0.5417092116588065
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.60741046520331
    onset: 0.5
    duration: 1.7700340043352525
    rise: 0.5432954982876996
    off_axis_deg: 14.421598661673936
    tremor: 0.04783693088369985
  label: back
  faults: []
- name: octagonal_prism-back-6
  object:
    shape: octagonal_prism
    mass: 0.051311660179787236
    friction: 1.4256471032765767
  sensor_noise: 1.7992845580538037
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6341307675227723
    onset: 0.5
    duration: 1.6534492116666932
    rise: 0.41271433517595624
    off_axis_deg: 12.39644985022956
    tremor: 0.00053024384293197
  label: back
  faults: []
- name: octagonal_prism-back-7
  object:
    shape: octagonal_prism
    mass: 0.3486554369980083
    friction: 1.1618944849793582
  sensor_noise: 1.157650788356814
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.258397900614711
    onset: 0.5
    duration: 1.5712931014436704
    rise: 0.20619023794065658
    off_axis_deg: 18.077555229702572
    tremor: 0.05273942792590448
  label: back
  faults: []
- name: octagonal_prism-back-8
  object:
    shape: octagonal_prism
    mass: 0.2361557551296622
    friction: 0.7586494314798421
  sensor_noise: 1.5755473850052946
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.708623777894838
    onset: 0.5
    duration: 1.5338417622221685
    rise: 0.4614281047855922
    off_axis_deg: 7.117301149425497
    tremor: 0.046806345780357896
  label: back
  faults: []
- name: octagonal_prism-back-9
  object:
    shape: octagonal_prism
    mass: 0.4524940950691982
    friction: 0.6033446121315557
  sensor_noise: 1.8074020925633254
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6761838522351145
    onset: 0.5
    duration: 1.575427777971749
    rise: 0.20719835646157253
    off_axis_deg: 11.157767806805241
    tremor: 0.05210768689201021
  label: back
  faults: []
- name: octagonal_prism-back-10
  object:
    shape: octagonal_prism
    mass: 0.2598070592540118
    friction: 1.440984385713521
  sensor_noise: 1.8773585933141084
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.3397676897312314
    onset: 0.5
    duration: 2.092814730408093
    rise: 0.743547216910124
    off_axis_deg: 14.256039351490806
    tremor: 0.07880929363927501
  label: back
  faults: []
- name: octagonal_prism-back-11
  object:
    shape: octagonal_prism
    mass: 0.4576715804958049
    friction: 1.1865106407294448
  sensor_noise: 0.7815391198408961
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5796642093673707
    onset: 0.5
    duration: 1.155357977180043
    rise: 0.2810331679560195
    off_axis_deg: 19.718046574258118
    tremor: 0.01651026365566923
  label: back
  faults: []
- name: octagonal_prism-back-12
  object:
    shape: octagonal_prism
    mass: 0.42813961396686234
    friction: 0.860489525387615
  sensor_noise: 0.6851019834377565
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.919550563749926
    onset: 0.5
    duration: 1.7562930589411307
    rise: 0.7495036739516354
    off_axis_deg: 14.909025251281252
    tremor: 0.03048827427906275
  label: back
  faults: []
- name: octagonal_prism-back-13
  object:
    shape: octagonal_prism
    mass: 0.4489723821568047
    friction: 0.658167507010625
  sensor_noise: 0.6225996350191014
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0234654972651174
    onset: 0.5
    duration: 1.4855829882496236
    rise: 0.5460566018989101
    off_axis_deg: 5.497753089274761
    tremor: 0.03654876358137139
  label: back
  faults: []
- name: octagonal_prism-back-14
  object:
    shape: octagonal_prism
    mass: 0.3735621320585868
    friction: 1.3782465854131452
  sensor_noise: 0.6278601725040311
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.507370452455268
    onset: 0.5
    duration: 1.4140655018713932
    rise: 0.20484967995921707
    off_axis_deg: 9.03918184732333
    tremor: 0.01663025138281454
  label: back
  faults: []
- name: octagonal_prism-back-15
  object:
    shape: octagonal_prism
    mass: 0.16668590898024666
    friction: 1.2786942337294551
  sensor_noise: 1.2694849186760904
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.0836302439847456
    onset: 0.5
    duration: 1.2937695587017406
    rise: 0.4890347989454857
    off_axis_deg: 10.389553685989366
    tremor: 0.03756393472859148
  label: back
  faults: []
- name: octagonal_prism-front-0
  object:
    shape: octagonal_prism
    mass: 0.2483585460969901
    friction: 1.461552919669698
  sensor_noise: 0.680184222271935
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.386863403528295
    onset: 0.5
    duration: 1.9078479269866644
    rise: 0.7752216490156816
    off_axis_deg: 19.710592781272435
    tremor: 0.015996443434015167
  label: front
  faults: []
- name: octagonal_prism-front-1
  object:
    shape: octagonal_prism
    mass: 0.06821632882373957
    friction: 0.5608804848558315
  sensor_noise: 0.8388862764533225
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.4858784198573942
    onset: 0.5
    duration: 2.0104717036939785
    rise: 0.5747629127381764
    off_axis_deg: 5.26574159381914
    tremor: 0.00914922532797238
  label: front
  faults: []
- name: octagonal_prism-front-2
  object:
    shape: octagonal_prism
    mass: 0.27623627999820816
    friction: 1.1480408186364968
  sensor_noise: 1.465386187996282
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.7565509362272653
    onset: 0.5
    duration: 1.6465145432077817
    rise: 0.7671082121805812
    off_axis_deg: 12.21929144027165
    tremor: 0.045560851857943785
  label: front
  faults: []
- name: octagonal_prism-front-3
  object:
    shape: octagonal_prism
    mass: 0.13624182173400554
    friction: 0.8706357512406467
  sensor_noise: 0.8405966500776287
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.263215509519702
    onset: 0.5
    duration: 1.8800720817605345
    rise: 0.4834480658517081
    off_axis_deg: 5.3500718046077145
    tremor: 0.04543797840928837
  label: front
  faults: []
- name: octagonal_prism-front-4
  object:
    shape: octagonal_prism
    mass: 0.385438628733798
    friction: 0.8277916327154577
  sensor_noise: 1.8307905217059819
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.224258144901482
    onset: 0.5
    duration: 1.9964774840257162
    rise: 0.7217509124484918
    off_axis_deg: 9.551097388801466
    tremor: 0.03833643322080809
  label: front
  faults: []
- name: octagonal_prism-front-5
  object:
    shape: octagonal_prism
    mass: 0.4029253371264728
    friction: 1.4724317315681712
  sensor_noise: 0.7426825379742775
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.0205905529918233
    onset: 0.5
    duration: 2.055820792973825
    rise: 0.7179684842319713
    off_axis_deg: 1.126166457934692
    tremor: 0.05394604925714495
  label: front
  faults: []
- name: octagonal_prism-front-6
  object:
    shape: octagonal_prism
    mass: 0.0834173577255097
    friction: 0.8142082826534028
  sensor_noise: 0.8977380973638187
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.820713028943488
    onset: 0.5
    duration: 1.9662193487580422
    rise: 0.5325247694652959
    off_axis_deg: 17.109791773976557
    tremor: 0.01087869427460726
  label: front
  faults: []
- name: octagonal_prism-front-7
  object:
    shape: octagonal_prism
    mass: 0.3084008973322595
    friction: 0.6236190558773026
  sensor_noise: 0.8982543961565902
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.7322323300220073
    onset: 0.5
    duration: 1.7801639236862956
    rise: 0.2928688463291416
    off_axis_deg: 17.14077369139516
    tremor: 0.005680708063305646
  label: front
  faults: []
- name: octagonal_prism-front-8
  object:
    shape: octagonal_prism
    mass: 0.3312795401291906
    friction: 0.7844054205788776
  sensor_noise: 1.784449744088533
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.415388399878297
    onset: 0.5
    duration: 1.577015475262963
    rise: 0.3604846752336729
    off_axis_deg: 18.496674088808334
    tremor: 0.07341759627675186
  label: front
  faults: []
- name: octagonal_prism-front-9
  object:
    shape: octagonal_prism
    mass: 0.0898452356482012
    friction: 1.246631819439516
  sensor_noise: 0.6919123782566042
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.25295995614808
    onset: 0.5
    duration: 1.3943326618851424
    rise: 0.3888400152081397
    off_axis_deg: 8.621827315864872
    tremor: 0.049516948757763565
  label: front
  faults: []
- name: octagonal_prism-front-10
  object:
    shape: octagonal_prism
    mass: 0.2673259925867709
    friction: 1.4444222713801274
  sensor_noise: 0.9524961101400664
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7929715327870666
    onset: 0.5
    duration: 1.921810973039755
    rise: 0.6651362493708326
    off_axis_deg: 5.839795781345735
    tremor: 0.04325883667709284
  label: front
  faults: []
- name: octagonal_prism-front-11
  object:
    shape: octagonal_prism
    mass: 0.34376713236156603
    friction: 1.1508329031425149
  sensor_noise: 0.8213309119019957
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.333198634281485
    onset: 0.5
    duration: 1.6766711841290185
    rise: 0.3798715094397146
    off_axis_deg: 0.47369838851413215
    tremor: 0.03497976394751524
  label: front
  faults: []
- name: octagonal_prism-front-12
  object:
    shape: octagonal_prism
    mass: 0.15422803580194433
    friction: 1.4408586401875678
  sensor_noise: 1.902216349724458
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.328444148489914
    onset: 0.5
    duration: 1.6721890723247408
    rise: 0.27183003704826436
    off_axis_deg: 13.219841834031744
    tremor: 0.011527519264344362
  label: front
  faults: []
- name: octagonal_prism-front-13
  object:
    shape: octagonal_prism
    mass: 0.19309452894664086
    friction: 0.514517673418713
  sensor_noise: 1.971590141112595
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.828865118345163
    onset: 0.5
    duration: 1.5213715230595979
    rise: 0.6281998751357415
    off_axis_deg: 12.066631945944547
    tremor: 0.07040005289182613
  label: front
  faults: []
- name: octagonal_prism-front-14
  object:
    shape: octagonal_prism
    mass: 0.32177061700133097
    friction: 0.5435156612538731
  sensor_noise: 1.5301810540501997
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.0584790291372594
    onset: 0.5
    duration: 2.060795862721154
    rise: 0.7250282715686891
    off_axis_deg: 10.330503886833416
    tremor: 0.02194785089502509
  label: front
  faults: []
- name: octagonal_prism-front-15
  object:
    shape: octagonal_prism
    mass: 0.18151138221705065
    friction: 0.7320576433259706
  sensor_noise: 1.49044273613272
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.930019374533192
    onset: 0.5
    duration: 1.1578728473273034
    rise: 0.3278139448643777
    off_axis_deg: 2.40750874016588
    tremor: 0.025400747254806264
  label: front
  faults: []
- name: octagonal_prism-up-0
  object:
    shape: octagonal_prism
    mass: 0.12896890571728292
    friction: 1.1934730014526642
  sensor_noise: 1.6104201476263174
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.979503685157134
    onset: 0.5
    duration: 1.5938639608734086
    rise: 0.23041656195424365
    off_axis_deg: 17.109909425084105
    tremor: 0.03837541680319958
  label: up
  faults: []
- name: octagonal_prism-up-1
  object:
    shape: octagonal_prism
    mass: 0.2742342621984173
    friction: 0.8042635868950103
  sensor_noise: 1.6274845342320536
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.3112356724915206
    onset: 0.5
    duration: 1.9875175796439848
    rise: 0.7322750272463998
    off_axis_deg: 14.680435539804703
    tremor: 0.068040877890275
  label: up
  faults: []
- name: octagonal_prism-up-2
  object:
    shape: octagonal_prism
    mass: 0.37172061401400136
    friction: 0.5387672289684406
  sensor_noise: 0.9176219782231638
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.3128291142856447
    onset: 0.5
    duration: 1.494770148171503
    rise: 0.5182784178088453
    off_axis_deg: 0.4589187244358861
    tremor: 0.06589874116801529
  label: up
  faults: []
- name: octagonal_prism-up-3
  object:
    shape: octagonal_prism
    mass: 0.44654989777623255
    friction: 1.1165477324357624
  sensor_noise: 0.7245858252857119
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.0356299659652164
    onset: 0.5
    duration: 2.2308517617172208
    rise: 0.7899548881383689
    off_axis_deg: 8.593552649924748
    tremor: 0.029103302148435466
  label: up
  faults: []
- name: octagonal_prism-up-4
  object:
    shape: octagonal_prism
    mass: 0.06593944849065807
    friction: 1.185457799759578
  sensor_noise: 0.731600220518482
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.9807476938551916
    onset: 0.5
    duration: 1.205147049985955
    rise: 0.20543238684834458
    off_axis_deg: 18.406860178642315
    tremor: 0.03778439365646894
  label: up
  faults: []
- name: octagonal_prism-up-5
  object:
    shape: octagonal_prism
    mass: 0.33825411230718616
    friction: 1.4991431584445074
  sensor_noise: 1.2154648036352635
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.217383152798988
    onset: 0.5
    duration: 1.3401250004144998
    rise: 0.25364548266639164
    off_axis_deg: 1.5852268723262508
    tremor: 0.07315728021559965
  label: up
  faults: []
- name: octagonal_prism-up-6
  object:
    shape: octagonal_prism
    mass: 0.1718830963194865
    friction: 0.536687449711257
  sensor_noise: 1.1521176528747077
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.416129287548191
    onset: 0.5
    duration: 1.9416398671965163
    rise: 0.6185775386059187
    off_axis_deg: 2.5197899369551435
    tremor: 0.028047565668671164
  label: up
  faults: []
- name: octagonal_prism-up-7
  object:
    shape: octagonal_prism
    mass: 0.36169497170155285
    friction: 0.6346740888382162
  sensor_noise: 0.8465496315370094
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.235105382445183
    onset: 0.5
    duration: 1.8437082130742017
    rise: 0.7451844541711532
    off_axis_deg: 7.558467722186759
    tremor: 0.07434278264677373
  label: up
  faults: []
- name: octagonal_prism-up-8
  object:
    shape: octagonal_prism
    mass: 0.4131759533743589
    friction: 0.9127890020896837
  sensor_noise: 0.7458389889765864
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.286697845948417
    onset: 0.5
    duration: 1.7560487183827291
    rise: 0.2676997210789919
    off_axis_deg: 19.884680983872357
    tremor: 0.005087981146470826
  label: up
  faults: []
- name: octagonal_prism-up-9
  object:
    shape: octagonal_prism
    mass: 0.07986705447259507
    friction: 1.3944442857533224
  sensor_noise: 1.963817191338292
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.710473299400828
    onset: 0.5
    duration: 1.9464834951517607
    rise: 0.5777911392149099
    off_axis_deg: 0.38779771336822977
    tremor: 0.028723827737508065
  label: up
  faults: []
- name: octagonal_prism-up-10
  object:
    shape: octagonal_prism
    mass: 0.23323602007863448
    friction: 1.3211308385071443
  sensor_noise: 0.5435409109319409
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.546454832300804
    onset: 0.5
    duration: 1.716115964611177
    rise: 0.42019239028620525
    off_axis_deg: 18.18845958407634
    tremor: 0.030785440896870728
  label: up
  faults: []
- name: octagonal_prism-up-11
  object:
    shape: octagonal_prism
    mass: 0.27088331021224504
    friction: 0.6638239079162547
  sensor_noise: 1.1387231583975708
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.718383796995826
    onset: 0.5
    duration: 1.4980525151196846
    rise: 0.5479880152404901
    off_axis_deg: 1.2641736074567134
    tremor: 0.013825150284412295
  label: up
  faults: []
- name: octagonal_prism-up-12
  object:
    shape: octagonal_prism
    mass: 0.2954088538386357
    friction: 1.358544455394075
  sensor_noise: 0.7516988774556246
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.4246042220169794
    onset: 0.5
    duration: 1.9028531173628203
    rise: 0.5707969611396968
    off_axis_deg: 3.7667094920103894
    tremor: 0.04898518936064911
  label: up
  faults: []
- name: octagonal_prism-up-13
  object:
    shape: octagonal_prism
    mass: 0.22821112907371938
    friction: 1.1400326231422244
  sensor_noise: 1.61802365347635
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.026564392632793
    onset: 0.5
    duration: 1.8299501764560844
    rise: 0.6025322635238353
    off_axis_deg: 0.7235354830704699
    tremor: 0.014154494666159536
  label: up
  faults: []
- name: octagonal_prism-up-14
  object:
    shape: octagonal_prism
    mass: 0.4235474482516219
    friction: 0.804605013326433
  sensor_noise: 0.6526184422576472
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.444167244593828
    onset: 0.5
    duration: 2.0165682658763955
    rise: 0.6728846433297844
    off_axis_deg: 19.258071350845874
    tremor: 0.05963584128607827
  label: up
  faults: []
- name: octagonal_prism-up-15
  object:
    shape: octagonal_prism
    mass: 0.47181853160408643
    friction: 0.8242188924985516
  sensor_noise: 1.2199998994489354
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.8137025656970338
    onset: 0.5
    duration: 2.1636023583277812
    rise: 0.6875910046397302
    off_axis_deg: 19.33241370144244
    tremor: 0.0399912843192851
  label: up
  faults: []
- name: octagonal_prism-down-0
  object:
    shape: octagonal_prism
    mass: 0.28032102901274886
    friction: 0.8549543905560307
  sensor_noise: 0.8841779360383739
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.226201090225857
    onset: 0.5
    duration: 1.4668476796837315
    rise: 0.5648730461953926
    off_axis_deg: 11.494716406495527
    tremor: 0.04006426745180727
  label: down
  faults: []
- name: octagonal_prism-down-1
  object:
    shape: octagonal_prism
    mass: 0.287579223096878
    friction: 1.3679099622235182
  sensor_noise: 0.5714759277555281
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.094854595671089
    onset: 0.5
    duration: 1.875436738066839
    rise: 0.5746092048732028
    off_axis_deg: 1.9681573481284742
    tremor: 0.035614519488566206
  label: down
  faults: []
- name: octagonal_prism-down-2
  object:
    shape: octagonal_prism
    mass: 0.38722190197122675
    friction: 1.238424400833829
  sensor_noise: 0.5041135340193841
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.9158324022398068
    onset: 0.5
    duration: 1.5796806828196248
    rise: 0.24941286873874266
    off_axis_deg: 13.0428348498368
    tremor: 0.057050440231274806
  label: down
  faults: []
- name: octagonal_prism-down-3
  object:
    shape: octagonal_prism
    mass: 0.4982298253151927
    friction: 0.6142247986552559
  sensor_noise: 0.9255673096766106
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.8282768575923445
    onset: 0.5
    duration: 1.426455028292359
    rise: 0.35903538511583466
    off_axis_deg: 14.419760671312808
    tremor: 0.00505443695718526
  label: down
  faults: []
- name: octagonal_prism-down-4
  object:
    shape: octagonal_prism
    mass: 0.2680114291442345
    friction: 1.457413675838598
  sensor_noise: 1.507551061856783
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.9643238900354123
    onset: 0.5
    duration: 1.7563973602466842
    rise: 0.7061113271268151
    off_axis_deg: 2.2763512079700288
    tremor: 0.060900660128217106
  label: down
  faults: []
- name: octagonal_prism-down-5
  object:
    shape: octagonal_prism
    mass: 0.33062982337977126
    friction: 0.7336099015189496
  sensor_noise: 1.2910369572076172
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.546841110771859
    onset: 0.5
    duration: 1.7307883654122795
    rise: 0.7583792773527278
    off_axis_deg: 2.985411464419141
    tremor: 0.058211485043855926
  label: down
  faults: []
- name: octagonal_prism-down-6
  object:
    shape: octagonal_prism
    mass: 0.05956554124246691
    friction: 0.7709892883525234
  sensor_noise: 0.9940290945722007
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.417673108047947
    onset: 0.5
    duration: 1.8406700763010755
    rise: 0.48273382707955464
    off_axis_deg: 13.373254167232995
    tremor: 0.02537778957039522
  label: down
  faults: []
- name: octagonal_prism-down-7
  object:
    shape: octagonal_prism
    mass: 0.1986584123737284
    friction: 0.5717438026190693
  sensor_noise: 1.960008549565467
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.783342651581414
    onset: 0.5
    duration: 1.4749571840835092
    rise: 0.4692159865244731
    off_axis_deg: 0.1404363933182151
    tremor: 0.07014241281651969
  label: down
  faults: []
- name: octagonal_prism-down-8
  object:
    shape: octagonal_prism
    mass: 0.26741552132915375
    friction: 1.4834157541710387
  sensor_noise: 1.334632337064555
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.056593673718352
    onset: 0.5
    duration: 1.8718387130410121
    rise: 0.5670211720460698
    off_axis_deg: 6.686542390559811
    tremor: 0.0034206318188454076
  label: down
  faults: []
- name: octagonal_prism-down-9
  object:
    shape: octagonal_prism
    mass: 0.16697406887299726
    friction: 0.8167213168282403
  sensor_noise: 0.9589504629184509
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.9911648672017948
    onset: 0.5
    duration: 2.0959177101100415
    rise: 0.7154662314968678
    off_axis_deg: 0.007520460195571399
    tremor: 0.0719617074256701
  label: down
  faults: []
- name: octagonal_prism-down-10
  object:
    shape: octagonal_prism
    mass: 0.17253148959847325
    friction: 1.213704840700831
  sensor_noise: 1.0076276499024919
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.600969506715931
    onset: 0.5
    duration: 1.6803453849252898
    rise: 0.7392598209490775
    off_axis_deg: 13.088001030047035
    tremor: 0.047948107864751795
  label: down
  faults: []
- name: octagonal_prism-down-11
  object:
    shape: octagonal_prism
    mass: 0.4904563964307538
    friction: 1.4608068752548409
  sensor_noise: 0.8595688072451563
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.001155587947492
    onset: 0.5
    duration: 1.2650674363421337
    rise: 0.43556204078194405
    off_axis_deg: 7.3033876505498245
    tremor: 0.0652803679685956
  label: down
  faults: []
- name: octagonal_prism-down-12
  object:
    shape: octagonal_prism
    mass: 0.4093692766055288
    friction: 0.6867352081637352
  sensor_noise: 0.6728014524646395
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.172333367245768
    onset: 0.5
    duration: 1.9737797941262356
    rise: 0.7861198594456642
    off_axis_deg: 11.963406420918526
    tremor: 0.03223408619100795
  label: down
  faults: []
- name: octagonal_prism-down-13
  object:
    shape: octagonal_prism
    mass: 0.23108204672023347
    friction: 1.442713381041574
  sensor_noise: 1.3740362325174944
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.639771093618877
    onset: 0.5
    duration: 1.4080359952827661
    rise: 0.3090619359318483
    off_axis_deg: 15.448554665749885
    tremor: 0.06019752650114673
  label: down
  faults: []
- name: octagonal_prism-down-14
  object:
    shape: octagonal_prism
    mass: 0.4599925370731856
    friction: 0.5772604421530838
  sensor_noise: 0.6129543713814429
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4717918889065014
    onset: 0.5
    duration: 1.818438996741024
    rise: 0.5984334535291689
    off_axis_deg: 10.884439660561826
    tremor: 0.04539146400418393
  label: down
  faults: []
- name: octagonal_prism-down-15
  object:
    shape: octagonal_prism
    mass: 0.18576333608114265
    friction: 0.667690642054011
  sensor_noise: 1.3348673542449647
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.86840799052561
    onset: 0.5
    duration: 1.7378604021016382
    rise: 0.3355609823710498
    off_axis_deg: 5.94962946503224
    tremor: 0.039369616901773846
  label: down
  faults: []
- name: octagonal_prism-joint_grasp-0
  object:
    shape: octagonal_prism
    mass: 0.1006391297001286
    friction: 1.2004438640762018
  sensor_noise: 0.942828718257354
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3262127596799984
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06700586426799203
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-1
  object:
    shape: octagonal_prism
    mass: 0.09551324964591529
    friction: 1.2469336982547234
  sensor_noise: 1.2234326740969403
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1545309677034107
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04810723257969027
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-2
  object:
    shape: octagonal_prism
    mass: 0.4191435372869127
    friction: 1.2763301694747697
  sensor_noise: 1.3588174932292514
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3188300855145709
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0766397088599464
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-3
  object:
    shape: octagonal_prism
    mass: 0.2579202196303086
    friction: 0.9996821724032311
  sensor_noise: 1.0132657651484136
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4756014179024012
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07523870219435996
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-4
  object:
    shape: octagonal_prism
    mass: 0.49473778285566716
    friction: 0.7778168087061343
  sensor_noise: 0.6608678625154191
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.32384998177891344
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09975242620087359
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-5
  object:
    shape: octagonal_prism
    mass: 0.10352416587452554
    friction: 0.7659562147845582
  sensor_noise: 1.5636450637233692
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4093254222670444
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08599779899010494
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-6
  object:
    shape: octagonal_prism
    mass: 0.41369657413408095
    friction: 0.5069401766710523
  sensor_noise: 1.8754521481199709
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3020018610948103
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04956826608135799
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-7
  object:
    shape: octagonal_prism
    mass: 0.19008529093094412
    friction: 0.8687093476250042
  sensor_noise: 1.942369359465193
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.23207322878361702
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08596654709564977
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-8
  object:
    shape: octagonal_prism
    mass: 0.24602553242371905
    friction: 1.4381035361579664
  sensor_noise: 0.7954580965211013
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2795800097459573
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07852109917264005
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-9
  object:
    shape: octagonal_prism
    mass: 0.4993440661699019
    friction: 1.413391958724191
  sensor_noise: 1.0918668361183543
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24947673881167565
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.026568531488810745
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-10
  object:
    shape: octagonal_prism
    mass: 0.26780982199369197
    friction: 0.5585146025374345
  sensor_noise: 1.079086139014416
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.46453689479754545
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.024278113796323445
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-11
  object:
    shape: octagonal_prism
    mass: 0.3352434152214742
    friction: 1.0388418752392985
  sensor_noise: 1.1613116573004378
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.10769019964387457
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.088208556895888
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-12
  object:
    shape: octagonal_prism
    mass: 0.3389828098716281
    friction: 0.6120645490078489
  sensor_noise: 1.718474960461037
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.10400270985462656
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02727654824136204
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-13
  object:
    shape: octagonal_prism
    mass: 0.4445587765366891
    friction: 1.0387875807035845
  sensor_noise: 0.6524132671125331
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.14820371452562697
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08854630592748237
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-14
  object:
    shape: octagonal_prism
    mass: 0.22015920880666745
    friction: 1.3761530595277263
  sensor_noise: 1.35526478087702
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.339988957946585
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07974330295666246
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-15
  object:
    shape: octagonal_prism
    mass: 0.06731377287066304
    friction: 1.4081076905047367
  sensor_noise: 1.8844781804679294
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4019592600567493
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07820244377877386
  label: joint_grasp
  faults: []
- name: octagonal_prism-twist-0
  object:
    shape: octagonal_prism
    mass: 0.052213868090786264
    friction: 0.7177420403703211
  sensor_noise: 0.8114692259814389
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.02768502145163245
    onset: 0.5
    duration: 1.016063847663822
    rise: 0.355012403823919
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-1
  object:
    shape: octagonal_prism
    mass: 0.4690612467905488
    friction: 1.2131608696716127
  sensor_noise: 0.7942081972389305
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.01619775469880446
    onset: 0.5
    duration: 1.224924661512521
    rise: 0.531430415370308
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-2
  object:
    shape: octagonal_prism
    mass: 0.49597620256379293
    friction: 1.4190560124620917
  sensor_noise: 1.3618184692045856
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.024790548164101187
    onset: 0.5
    duration: 1.3478593639459235
    rise: 0.4379648279610616
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-3
  object:
    shape: octagonal_prism
    mass: 0.35252365262062263
    friction: 1.478058438049766
  sensor_noise: 1.5223905093853256
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.02607552513231136
    onset: 0.5
    duration: 1.4046959796990097
    rise: 0.375293417665725
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-4
  object:
    shape: octagonal_prism
    mass: 0.4944423976874879
    friction: 1.4750724122304795
  sensor_noise: 0.8519389510620893
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.010466774896950401
    onset: 0.5
    duration: 1.2601688153368358
    rise: 0.33449912042610747
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-5
  object:
    shape: octagonal_prism
    mass: 0.4827692944798312
    friction: 0.5704877417912135
  sensor_noise: 0.8531356184765984
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.0330848797968374
    onset: 0.5
    duration: 0.9956967431150138
    rise: 0.2505591010163747
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-6
  object:
    shape: octagonal_prism
    mass: 0.47898050633935885
    friction: 0.7688216240093914
  sensor_noise: 1.5444188039401727
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03342718711385076
    onset: 0.5
    duration: 1.4449845960444114
    rise: 0.47852113957501813
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-7
  object:
    shape: octagonal_prism
    mass: 0.21597673788946986
    friction: 0.8296937750174218
  sensor_noise: 1.2406096198877579
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.01996328219395658
    onset: 0.5
    duration: 1.4141009063804388
    rise: 0.45338566550190046
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-8
  object:
    shape: octagonal_prism
    mass: 0.111691611415134
    friction: 0.9871654756975395
  sensor_noise: 0.9006590927329607
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03590154977674898
    onset: 0.5
    duration: 1.4309668892863374
    rise: 0.4826307740632793
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-9
  object:
    shape: octagonal_prism
    mass: 0.13317841571479283
    friction: 0.8458245083193549
  sensor_noise: 1.4249363028951054
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.02622049865598531
    onset: 0.5
    duration: 0.8831079560263242
    rise: 0.2762425478446554
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-10
  object:
    shape: octagonal_prism
    mass: 0.1374737232143775
    friction: 0.9024755055878089
  sensor_noise: 1.341864090056081
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.030937941425957176
    onset: 0.5
    duration: 1.1032288634077607
    rise: 0.21941072884882448
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-11
  object:
    shape: octagonal_prism
    mass: 0.41767414093359406
    friction: 0.8754083651880875
  sensor_noise: 1.4663566512423458
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.018388478051919878
    onset: 0.5
    duration: 1.3718227058575962
    rise: 0.4215088540890991
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-12
  object:
    shape: octagonal_prism
    mass: 0.3302821284460239
    friction: 0.5627029427045938
  sensor_noise: 0.8991195498463713
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03534844634971921
    onset: 0.5
    duration: 1.3768388972609173
    rise: 0.5166941479320637
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-13
  object:
    shape: octagonal_prism
    mass: 0.342404042650427
    friction: 0.782033816667785
  sensor_noise: 1.0297613901451943
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.033806517926349255
    onset: 0.5
    duration: 1.1083014028374727
    rise: 0.2894499412382242
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-14
  object:
    shape: octagonal_prism
    mass: 0.3490634223971738
    friction: 1.418830962474002
  sensor_noise: 0.5237309048913077
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03962122059324287
    onset: 0.5
    duration: 0.9512143583626903
    rise: 0.2691264141317642
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-15
  object:
    shape: octagonal_prism
    mass: 0.2376462925842283
    friction: 0.6141623460251034
  sensor_noise: 0.6075311662341893
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03822948012736144
    onset: 0.5
    duration: 1.437100862565392
    rise: 0.24797272862131595
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-bump-0
  object:
    shape: octagonal_prism
    mass: 0.06956930636264566
    friction: 1.4915607868241536
  sensor_noise: 1.9670073961048073
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.330677785482593
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-1
  object:
    shape: octagonal_prism
    mass: 0.15012868420602313
    friction: 0.6662550516182691
  sensor_noise: 1.1373119929767643
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.452676078064135
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-2
  object:
    shape: octagonal_prism
    mass: 0.09812840297562911
    friction: 1.0917632629665788
  sensor_noise: 0.9441636411677984
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.045517072588183
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-3
  object:
    shape: octagonal_prism
    mass: 0.3363453855141024
    friction: 1.0966369976153656
  sensor_noise: 1.7234422013711996
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.446314745319887
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-4
  object:
    shape: octagonal_prism
    mass: 0.2668737218514706
    friction: 1.165398858177043
  sensor_noise: 1.388332701773041
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 7.888730728048059
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-5
  object:
    shape: octagonal_prism
    mass: 0.23503731090542312
    friction: 0.9615140047301407
  sensor_noise: 1.7277602213543528
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.638645435900909
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-6
  object:
    shape: octagonal_prism
    mass: 0.1845298574128048
    friction: 1.0313257925278212
  sensor_noise: 1.250399914782109
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.688387717710029
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-7
  object:
    shape: octagonal_prism
    mass: 0.27417199718000507
    friction: 1.1729915823330916
  sensor_noise: 1.9470897522474933
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.16425645801306
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-8
  object:
    shape: octagonal_prism
    mass: 0.11015885337745163
    friction: 1.0041595985456202
  sensor_noise: 0.6299646122044374
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.038120410783195
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-9
  object:
    shape: octagonal_prism
    mass: 0.1523115954298967
    friction: 0.8079390099601833
  sensor_noise: 1.277266582736485
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.6212007582245085
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-10
  object:
    shape: octagonal_prism
    mass: 0.34480896269483385
    friction: 0.618040233246906
  sensor_noise: 1.4284536297319654
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 8.392772902590027
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-11
  object:
    shape: octagonal_prism
    mass: 0.20376890280518456
    friction: 1.3256325130917528
  sensor_noise: 1.2296666412983062
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.369115050913115
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-12
  object:
    shape: octagonal_prism
    mass: 0.054519059908187645
    friction: 0.8829254261715169
  sensor_noise: 1.4334006378527389
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 5.232365329104912
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-13
  object:
    shape: octagonal_prism
    mass: 0.0798439730570662
    friction: 1.19807397071053
  sensor_noise: 1.355030633293605
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.420736282475474
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-14
  object:
    shape: octagonal_prism
    mass: 0.4710892492695443
    friction: 1.1466983808490232
  sensor_noise: 0.6375483023688745
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.653611485965147
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-15
  object:
    shape: octagonal_prism
    mass: 0.23768014420390216
    friction: 0.7433034438265875
  sensor_noise: 0.6632865838019485
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 7.863448737456811
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-insist-0
  object:
    shape: octagonal_prism
    mass: 0.40588603878542373
    friction: 1.198361648629609
  sensor_noise: 1.7037298033202273
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.966859565867429
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.6119622790300339
    tremor: 0.007088509111467776
    rate: 8.043697529306453
  label: back
  faults: []
- name: octagonal_prism-insist-1
  object:
    shape: octagonal_prism
    mass: 0.2523298527839818
    friction: 0.9161258958225978
  sensor_noise: 1.0819136553201048
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.618660535040819
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.337256578326825
    tremor: 0.06545485974798433
    rate: 4.091539187897726
  label: back
  faults: []
- name: octagonal_prism-insist-2
  object:
    shape: octagonal_prism
    mass: 0.14302461684250223
    friction: 0.9650608158601872
  sensor_noise: 1.3462285532474547
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.366281511401043
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.11734989003081
    tremor: 0.02305208720503768
    rate: 6.436710070438384
  label: back
  faults: []
- name: octagonal_prism-insist-3
  object:
    shape: octagonal_prism
    mass: 0.39556564031218405
    friction: 0.6058612770962352
  sensor_noise: 1.2744395531848232
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.532708291033881
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.961945572451214
    tremor: 0.031528556038024284
    rate: 6.194262500090379
  label: back
  faults: []
- name: octagonal_prism-insist-4
  object:
    shape: octagonal_prism
    mass: 0.4669190699319106
    friction: 1.432059311278858
  sensor_noise: 1.3016019059397896
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.790384749978285
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.491353763902987
    tremor: 0.06630805963296042
    rate: 8.953982150737758
  label: back
  faults: []
- name: octagonal_prism-insist-5
  object:
    shape: octagonal_prism
    mass: 0.18829047797615828
    friction: 0.5882947454089871
  sensor_noise: 1.43647830453301
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.171099298184
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.022221554554534
    tremor: 0.06766109895720225
    rate: 6.25427620108582
  label: back
  faults: []
- name: octagonal_prism-insist-6
  object:
    shape: octagonal_prism
    mass: 0.20407308708017563
    friction: 1.3108551167189137
  sensor_noise: 1.717616363055406
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.391878356606858
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.9465403291322816
    tremor: 0.06159453193528981
    rate: 4.116605423567297
  label: back
  faults: []
- name: octagonal_prism-insist-7
  object:
    shape: octagonal_prism
    mass: 0.21312842587443803
    friction: 0.8939589247261353
  sensor_noise: 1.3913880158744238
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.683510729404231
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.197502409737961
    tremor: 0.00838758382675823
    rate: 6.962671731702514
  label: back
  faults: []
- name: octagonal_prism-insist-8
  object:
    shape: octagonal_prism
    mass: 0.36642448076314144
    friction: 1.3423686327477382
  sensor_noise: 0.9483457430572556
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.173714156705772
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.777655765393272
    tremor: 0.012502256190519798
    rate: 4.813863079201439
  label: back
  faults: []
- name: octagonal_prism-insist-9
  object:
    shape: octagonal_prism
    mass: 0.3220174983869461
    friction: 0.6417918594340071
  sensor_noise: 0.5785170635713388
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.521945856971732
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.8683777960371146
    tremor: 0.07164436852412553
    rate: 7.432787448674047
  label: back
  faults: []
- name: octagonal_prism-insist-10
  object:
    shape: octagonal_prism
    mass: 0.1847527193780446
    friction: 1.42853854539808
  sensor_noise: 1.971260879973892
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.454225209215169
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.32864629027144
    tremor: 0.03430774755220188
    rate: 2.284707998512525
  label: back
  faults: []
- name: octagonal_prism-insist-11
  object:
    shape: octagonal_prism
    mass: 0.3951071115865285
    friction: 0.5838631766355115
  sensor_noise: 1.0431498828412207
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.942393519735518
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.2787162891444677
    tremor: 0.06652930322320814
    rate: 7.3000310762139815
  label: back
  faults: []
- name: octagonal_prism-insist-12
  object:
    shape: octagonal_prism
    mass: 0.33421919250362603
    friction: 0.6181372480413682
  sensor_noise: 0.8191825587822844
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.696159737926585
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.044709530333215
    tremor: 0.07142052293369835
    rate: 7.0390027720214645
  label: back
  faults: []
- name: octagonal_prism-insist-13
  object:
    shape: octagonal_prism
    mass: 0.36907571644684284
    friction: 1.3475095124716316
  sensor_noise: 1.073760918501998
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.08670285079193
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.384004947514015
    tremor: 0.01833288771436065
    rate: 3.5234704767948646
  label: back
  faults: []
- name: octagonal_prism-insist-14
  object:
    shape: octagonal_prism
    mass: 0.23149158899088923
    friction: 0.5799115617940863
  sensor_noise: 1.7237219950653555
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.9293083629223515
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.22097533430725
    tremor: 0.01851508406714678
    rate: 6.475277012169463
  label: back
  faults: []
- name: octagonal_prism-insist-15
  object:
    shape: octagonal_prism
    mass: 0.15416972457638392
    friction: 0.6660266926334749
  sensor_noise: 0.6317003656033122
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.712008170058288
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.4677604610968307
    tremor: 0.038350091445704726
    rate: 9.384110047359805
  label: back
  faults: []
- name: octagonal_prism-approach-0
  object:
    shape: octagonal_prism
    mass: 0.2334590792629333
    friction: 0.612263403467888
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0379965439306604
    displacement:
    - 0.33460026021868877
    - 0.19214275980470735
    - 0.013585279398232826
    turn_deg:
    - 20.759885598953982
    - 2.2401643711599046
    - -85.72027066594586
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9157832692240526
    onset: 2.3404551449395257
    duration: 1.6023351527271996
    rise: 0.5454259882137948
    off_axis_deg: 15.68249109171301
    tremor: 0.06509751324847159
  label: approach
  faults: []
- name: octagonal_prism-approach-1
  object:
    shape: octagonal_prism
    mass: 0.08921441622440665
    friction: 0.6865492981989563
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.77307045119623
    displacement:
    - -0.18416855991814857
    - -0.1419007597214784
    - -0.12465916380847002
    turn_deg:
    - -1.0190686647734253
    - 14.766748776548503
    - -72.01227427713573
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2704121322712845
    onset: 1.96181713127419
    duration: 1.809834422132608
    rise: 0.33834868393368656
    off_axis_deg: 19.61329718928491
    tremor: 0.055877674859543564
  label: approach
  faults: []
- name: octagonal_prism-approach-2
  object:
    shape: octagonal_prism
    mass: 0.2916323045046516
    friction: 1.1330884848028842
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2037194800374953
    displacement:
    - 0.09260270050194856
    - 0.3958126703459781
    - 0.19635913367389699
    turn_deg:
    - -1.4733638007059746
    - 0.7496649684786839
    - -28.589440253878372
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0543930857119816
    onset: 1.9128833171576791
    duration: 1.5196499487064936
    rise: 0.4905329507724937
    off_axis_deg: 5.513878982280687
    tremor: 0.06275532510413694
  label: approach
  faults: []
- name: octagonal_prism-approach-3
  object:
    shape: octagonal_prism
    mass: 0.18465923155155117
    friction: 0.9003912921725382
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8882310496753171
    displacement:
    - -0.30503796417328977
    - -0.09226149704831677
    - 0.19026960787601147
    turn_deg:
    - -18.756064850726354
    - -21.545933477842457
    - -66.39226531729437
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.059011230944026
    onset: 1.9581184830232519
    duration: 1.575556649036258
    rise: 0.21701652468725108
    off_axis_deg: 11.543526580725576
    tremor: 0.040147602181887454
  label: approach
  faults: []
- name: octagonal_prism-approach-4
  object:
    shape: octagonal_prism
    mass: 0.3103085257974963
    friction: 0.5213064998792488
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6422795619007109
    displacement:
    - -0.25400411648441934
    - 0.11269245906469828
    - 0.049703898166953954
    turn_deg:
    - 16.313038250796286
    - 1.7971059718367255
    - 28.953788870169717
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6550305956510794
    duration: 1.3351740491882929
    rise: 0.24852494886845972
    off_axis_deg: 15.172586390235207
    tremor: 0.04460904517718358
  label: approach
  faults: []
- name: octagonal_prism-approach-5
  object:
    shape: octagonal_prism
    mass: 0.26996796070298246
    friction: 0.6797241812519066
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9255755857029426
    displacement:
    - -0.33460511653545394
    - -0.07566799546310088
    - -0.22082101197540477
    turn_deg:
    - -19.335699698064552
    - 0.17365309973015994
    - 49.85182991447428
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1505805778391305
    onset: 2.216910009556673
    duration: 1.9055057002969953
    rise: 0.7920728779895896
    off_axis_deg: 4.572186183514743
    tremor: 0.010024548303008772
  label: approach
  faults: []
- name: octagonal_prism-approach-6
  object:
    shape: octagonal_prism
    mass: 0.1557457017839773
    friction: 0.8454216179677077
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0289513382445055
    displacement:
    - 0.21296678079903344
    - 0.21865760111485072
    - -0.11696413766843523
    turn_deg:
    - -5.479742647226155
    - 1.0657940742417935
    - 38.81751991262527
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9227663003060766
    onset: 2.1845074773303383
    duration: 1.1908488718571566
    rise: 0.2200663527901432
    off_axis_deg: 6.277776586119144
    tremor: 0.033619032562783285
  label: approach
  faults: []
- name: octagonal_prism-approach-7
  object:
    shape: octagonal_prism
    mass: 0.4902647994162584
    friction: 1.4898371427510833
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9952534325815016
    displacement:
    - 0.1603674573449137
    - 0.3420475144899578
    - 0.18034072758096306
    turn_deg:
    - -18.34516939965195
    - -0.6563408897530489
    - -8.301477875493617
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.094835139741855
    onset: 1.7763561640678565
    duration: 2.1631309809651977
    rise: 0.7307545227906342
    off_axis_deg: 3.8766170603662764
    tremor: 0.07535629869734331
  label: approach
  faults: []
- name: octagonal_prism-approach-8
  object:
    shape: octagonal_prism
    mass: 0.23049979848536312
    friction: 1.2151896482068492
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8361572386792381
    displacement:
    - 0.3384837675732985
    - 0.04296121722553056
    - -0.3095519151229977
    turn_deg:
    - -0.24660271956221594
    - 14.832984024161403
    - -86.10874881037581
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.497058499568386
    duration: 1.5591585046694925
    rise: 0.7013292909698383
    off_axis_deg: 3.217233630080447
    tremor: 0.033968140056505315
  label: approach
  faults: []
- name: octagonal_prism-approach-9
  object:
    shape: octagonal_prism
    mass: 0.2421357439838499
    friction: 1.2022875905945551
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.70125103777753
    displacement:
    - -0.2847932670190115
    - 0.06741024355433659
    - -0.07099911939954393
    turn_deg:
    - 26.45205815488731
    - -7.6949670930851015
    - -53.84570756836821
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8552549594995114
    onset: 1.2742106134964417
    duration: 1.2703195417150324
    rise: 0.33715138990342647
    off_axis_deg: 12.760693158607463
    tremor: 0.056549119351402534
  label: approach
  faults: []
- name: octagonal_prism-approach-10
  object:
    shape: octagonal_prism
    mass: 0.2116514690725958
    friction: 1.2668409668058835
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2095038695901872
    displacement:
    - -0.40656814666739755
    - 0.10392203251020349
    - -0.18217614771889867
    turn_deg:
    - -6.100528561989352
    - -2.2776350277566304
    - -25.90124792297165
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.13705069646435
    onset: 2.402271104915534
    duration: 1.9373766186621562
    rise: 0.44483549054738675
    off_axis_deg: 19.458560616594447
    tremor: 0.05592834540860113
  label: approach
  faults: []
- name: octagonal_prism-approach-11
  object:
    shape: octagonal_prism
    mass: 0.4937646495259746
    friction: 0.5611639844922365
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7060530590754915
    displacement:
    - 0.30669674664829255
    - -0.06495736280405157
    - 0.11037233242560021
    turn_deg:
    - 3.3989149246626194
    - -1.181537871824108
    - 62.033065663265944
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8545947031706707
    onset: 2.1642245346661437
    duration: 1.844681087064123
    rise: 0.3501334890257159
    off_axis_deg: 6.381441081374453
    tremor: 0.06777455458282436
  label: approach
  faults: []
- name: octagonal_prism-approach-12
  object:
    shape: octagonal_prism
    mass: 0.09959736664562589
    friction: 0.5437887992760679
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1903452541998578
    displacement:
    - 0.24101575495463262
    - 0.4047291873985233
    - -0.3713349805196015
    turn_deg:
    - -0.19422540339423433
    - 1.8848666620711645
    - -7.776096326172208
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.525754989788868
    onset: 2.0959751634054737
    duration: 1.6633489017321408
    rise: 0.491920069173573
    off_axis_deg: 11.8703198907643
    tremor: 0.02813594638979633
  label: approach
  faults: []
- name: octagonal_prism-approach-13
  object:
    shape: octagonal_prism
    mass: 0.14873351188731948
    friction: 1.3950072168224956
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0311669668316141
    displacement:
    - 0.22189382751530534
    - 0.14137159537995503
    - -0.3744411610737632
    turn_deg:
    - 16.776676822754084
    - 12.294539194281134
    - -13.097865831219636
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4733603265529083
    onset: 2.5010311460675565
    duration: 1.6369480618997734
    rise: 0.2688880471615181
    off_axis_deg: 7.013676698244797
    tremor: 0.06409244535578265
  label: approach
  faults: []
- name: octagonal_prism-approach-14
  object:
    shape: octagonal_prism
    mass: 0.3432959160294443
    friction: 1.0551908288569118
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9401558831102201
    displacement:
    - 0.551315392828546
    - -0.08037138008157964
    - -0.18039156405368661
    turn_deg:
    - 3.4608766548205883
    - -20.176452517937246
    - 47.173746698953295
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6260363575144863
    duration: 1.9591145499785523
    rise: 0.5181182840681082
    off_axis_deg: 16.290739541124267
    tremor: 0.04850507076348943
  label: approach
  faults: []
- name: octagonal_prism-approach-15
  object:
    shape: octagonal_prism
    mass: 0.15876355277394472
    friction: 1.185538061704675
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1825882966568626
    displacement:
    - 0.4167619018252103
    - -0.12978845269859227
    - -0.06092769881794111
    turn_deg:
    - -25.629448696917983
    - 0.8042870395889768
    - 82.11198515154823
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.306935119562349
    onset: 1.9710684640381557
    duration: 2.1412624964240314
    rise: 0.6761839525440192
    off_axis_deg: 12.90353918568471
    tremor: 0.025259072155027536
  label: approach
  faults: []
- name: octagonal_prism-sequence-front-up
  object:
    shape: octagonal_prism
    mass: 0.2932709628093028
    friction: 1.145935731864287
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.2123066590620795
    onset: 0.5
    duration: 1.3432653023835066
    rise: 0.3330230737348716
    off_axis_deg: 14.198042790266372
    tremor: 0.005345508141878765
  - kind: pull
    direction: up
    magnitude: 3.7017167677528726
    onset: 2.6432653023835067
    duration: 1.707233262830215
    rise: 0.3306250264800804
    off_axis_deg: 4.9598285639816115
    tremor: 0.03123761298484502
  - kind: pull
    direction: back
    magnitude: 3.027718206543993
    onset: 5.150498565213721
    duration: 1.6315031357787237
    rise: 0.7581955284842332
    off_axis_deg: 7.666766090464359
    tremor: 0.03167044018603685
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-down
  object:
    shape: octagonal_prism
    mass: 0.43963597340203964
    friction: 0.585812041215388
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.4667512662321913
    onset: 0.5
    duration: 1.9800765238655276
    rise: 0.7537065894746382
    off_axis_deg: 0.0001608102989036908
    tremor: 0.04864965442050559
  - kind: pull
    direction: down
    magnitude: 2.7193334245679304
    onset: 3.280076523865527
    duration: 1.124896556875791
    rise: 0.2349743651220475
    off_axis_deg: 4.701819021624569
    tremor: 0.024368202890733503
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.2049730807413175
    duration: 1.2626459396658307
    rise: 0.41027056592756367
    off_axis_deg: 2.5690674290972138
    tremor: 0.07030591284911743
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-twist
  object:
    shape: octagonal_prism
    mass: 0.32920006233416693
    friction: 0.5994577582659626
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.594531982176845
    onset: 0.5
    duration: 1.4223682332794887
    rise: 0.4575499105440325
    off_axis_deg: 2.973788663385013
    tremor: 0.06314129140179026
  - kind: torque
    axis: roll
    magnitude: 0.01680551293023801
    onset: 2.7223682332794885
    duration: 1.133209493601109
    rise: 0.4989845521330723
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.655577726880598
    duration: 1.347341349202393
    rise: 0.20972647286840615
    off_axis_deg: 5.529172248924312
    tremor: 0.05400839138580203
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-bump
  object:
    shape: octagonal_prism
    mass: 0.36122102225904174
    friction: 0.6692842197159984
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.2631056001996748
    onset: 0.5
    duration: 1.8323842254496259
    rise: 0.6398739457652173
    off_axis_deg: 1.6627868118543576
    tremor: 0.05578811875955143
  - kind: impulse
    direction: down
    magnitude: 7.48371857877429
    onset: 3.132384225449626
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.9523842254496264
    duration: 1.4026409803086357
    rise: 0.2541439846789364
    off_axis_deg: 12.32333970899051
    tremor: 0.0023488316193665958
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-front
  object:
    shape: octagonal_prism
    mass: 0.29521404840138177
    friction: 1.1262188831109252
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.3105401748328678
    onset: 0.5
    duration: 1.7622741263563508
    rise: 0.2651882211708202
    off_axis_deg: 14.040889618952097
    tremor: 0.0267075409416168
  - kind: pull
    direction: front
    magnitude: 2.8738085330617817
    onset: 3.0622741263563507
    duration: 1.1713723222420709
    rise: 0.2900215975456362
    off_axis_deg: 12.425770550137688
    tremor: 0.014164109405322938
  - kind: pull
    direction: back
    magnitude: 3.843029236567809
    onset: 5.033646448598422
    duration: 1.5571530907609872
    rise: 0.49501169458168487
    off_axis_deg: 1.337108569997898
    tremor: 0.03860796572910867
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-down
  object:
    shape: octagonal_prism
    mass: 0.15697775620447962
    friction: 1.4733234899422174
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.6241280563172253
    onset: 0.5
    duration: 1.8450232141380076
    rise: 0.7351362602061988
    off_axis_deg: 1.6923246291018224
    tremor: 0.060880820544981555
  - kind: pull
    direction: down
    magnitude: 2.2848092871525227
    onset: 3.145023214138008
    duration: 1.5105722810264735
    rise: 0.3104620358414293
    off_axis_deg: 4.400647835010347
    tremor: 0.06692229019148269
  - kind: pull
    direction: back
    magnitude: 2.5753356168218735
    onset: 5.455595495164482
    duration: 1.8314269567408445
    rise: 0.5233496214953395
    off_axis_deg: 14.07207753449503
    tremor: 0.0633034160582233
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-twist
  object:
    shape: octagonal_prism
    mass: 0.1397385220958079
    friction: 0.5472672371755377
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.930524451899716
    onset: 0.5
    duration: 1.4758215729780173
    rise: 0.6418241134230374
    off_axis_deg: 13.821364094056573
    tremor: 0.0030745253587292965
  - kind: torque
    axis: -pitch
    magnitude: 0.017248350511674986
    onset: 2.7758215729780176
    duration: 1.3373922388101793
    rise: 0.31342264527888125
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.325550749235031
    onset: 4.9132138117881965
    duration: 2.188095461368303
    rise: 0.7449503298670517
    off_axis_deg: 2.516808735851712
    tremor: 0.057286217870421104
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-bump
  object:
    shape: octagonal_prism
    mass: 0.331097065639203
    friction: 1.4125888925240893
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.944464242688231
    onset: 0.5
    duration: 1.358020034963135
    rise: 0.3844876820648814
    off_axis_deg: 4.152957508630484
    tremor: 0.06165590688027489
  - kind: impulse
    direction: up
    magnitude: 3.7472465113688775
    onset: 2.658020034963135
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.4544336753672353
    onset: 3.4780200349631354
    duration: 1.543703889716835
    rise: 0.5816638447711098
    off_axis_deg: 11.702416158550548
    tremor: 0.03407268462809756
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-front
  object:
    shape: octagonal_prism
    mass: 0.1494658132453407
    friction: 1.0219695575383034
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.913558387123877
    onset: 0.5
    duration: 1.6040971036589684
    rise: 0.3942273531781392
    off_axis_deg: 4.097405550954822
    tremor: 0.03343909716549013
  - kind: pull
    direction: front
    magnitude: 1.6235208349992307
    onset: 2.9040971036589687
    duration: 2.018600742564269
    rise: 0.5701680684491774
    off_axis_deg: 7.050805453714277
    tremor: 0.038573528316427026
  - kind: pull
    direction: back
    magnitude: 3.1732207603913114
    onset: 5.722697846223237
    duration: 2.0811303930034164
    rise: 0.6213443977069595
    off_axis_deg: 11.660030145568086
    tremor: 0.06799181671277826
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-up
  object:
    shape: octagonal_prism
    mass: 0.16350790611065436
    friction: 1.1899813981704166
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.6099791601486202
    onset: 0.5
    duration: 1.5543852765850998
    rise: 0.6284494192684005
    off_axis_deg: 19.441114853734703
    tremor: 0.03380664900953262
  - kind: pull
    direction: up
    magnitude: 2.1358593601509233
    onset: 2.8543852765850994
    duration: 1.622417350159722
    rise: 0.44855620602657975
    off_axis_deg: 12.610183625227048
    tremor: 0.006955855701659779
  - kind: pull
    direction: back
    magnitude: 3.08129250229723
    onset: 5.276802626744821
    duration: 2.0640697833479495
    rise: 0.5830236711447507
    off_axis_deg: 18.456268766421605
    tremor: 0.04068781897209234
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-twist
  object:
    shape: octagonal_prism
    mass: 0.0644153849934328
    friction: 1.3825396401539778
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.82463457229745
    onset: 0.5
    duration: 2.216695366856377
    rise: 0.7445356735145827
    off_axis_deg: 6.663951551173392
    tremor: 0.06904266825251226
  - kind: torque
    axis: yaw
    magnitude: 0.02632037656757498
    onset: 3.5166953668563767
    duration: 1.372215359414213
    rise: 0.37025734736218724
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.785360470775975
    onset: 5.688910726270589
    duration: 1.4113129248794325
    rise: 0.45265441163235803
    off_axis_deg: 4.171120583985061
    tremor: 0.05735439989475646
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-bump
  object:
    shape: octagonal_prism
    mass: 0.13374607712032882
    friction: 1.1016288745038123
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4191304302513856
    onset: 0.5
    duration: 1.5692817798331122
    rise: 0.6916754892918358
    off_axis_deg: 8.120458069268054
    tremor: 0.007054109661180812
  - kind: impulse
    direction: front
    magnitude: 4.828747595874665
    onset: 2.869281779833112
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.689281779833112
    duration: 1.901418948408047
    rise: 0.7712838419152108
    off_axis_deg: 13.067615251456928
    tremor: 0.004243465309936241
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-front
  object:
    shape: octagonal_prism
    mass: 0.3502742162778628
    friction: 0.5442326209873746
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.014071475931104215
    onset: 0.5
    duration: 1.1196768931737373
    rise: 0.3069508421077104
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.1120413135262877
    onset: 2.4196768931737376
    duration: 1.8755707054727588
    rise: 0.4001327345572254
    off_axis_deg: 3.4082429280363358
    tremor: 0.007519191557602012
  - kind: pull
    direction: back
    magnitude: 3.072936076403345
    onset: 5.0952475986464965
    duration: 1.7410763607869906
    rise: 0.5488552368458378
    off_axis_deg: 6.651797617954673
    tremor: 0.058812311964085255
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-up
  object:
    shape: octagonal_prism
    mass: 0.17992407008524763
    friction: 1.2545266109265987
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03958399717765426
    onset: 0.5
    duration: 1.4595605965710279
    rise: 0.4082749896787433
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.7530435054004636
    onset: 2.7595605965710277
    duration: 1.9685370571552523
    rise: 0.6177583197761696
    off_axis_deg: 17.780949063691804
    tremor: 0.05231528999047844
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.52809765372628
    duration: 1.9192195912081307
    rise: 0.5294826560043271
    off_axis_deg: 4.2322397762641355
    tremor: 0.06038594280078571
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-down
  object:
    shape: octagonal_prism
    mass: 0.37095389133448214
    friction: 1.1915152918545355
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.020742906960814777
    onset: 0.5
    duration: 1.2479926728265291
    rise: 0.39115534955015285
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.1849604721041445
    onset: 2.5479926728265294
    duration: 2.1013991285228446
    rise: 0.6354928302190694
    off_axis_deg: 5.779147210629294
    tremor: 0.07309163599333166
  - kind: pull
    direction: back
    magnitude: 4.13759829542726
    onset: 5.449391801349374
    duration: 1.6149022570236256
    rise: 0.6880640447101467
    off_axis_deg: 19.452460740134764
    tremor: 0.071240186587167
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-bump
  object:
    shape: octagonal_prism
    mass: 0.3384799234976211
    friction: 1.2208653297584409
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.026023180244117983
    onset: 0.5
    duration: 1.0760216155317859
    rise: 0.27967279173117016
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: front
    magnitude: 3.5063444903757475
    onset: 2.376021615531786
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.301365702795489
    onset: 3.1960216155317864
    duration: 1.5806298397960779
    rise: 0.2742521216095486
    off_axis_deg: 3.583385066935443
    tremor: 0.04702252413785945
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-front
  object:
    shape: octagonal_prism
    mass: 0.2482973531673583
    friction: 1.415312850921132
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.766030343785224
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.7174645927416936
    onset: 1.32
    duration: 1.9049372100424544
    rise: 0.6971149223771016
    off_axis_deg: 9.442280118514553
    tremor: 0.04506440789059546
  - kind: pull
    direction: back
    magnitude: 2.2172102174152353
    onset: 4.024937210042454
    duration: 1.6641636332417447
    rise: 0.5448535734305323
    off_axis_deg: 3.8318217255901055
    tremor: 0.04310327804561414
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-up
  object:
    shape: octagonal_prism
    mass: 0.30187648800916467
    friction: 1.2097900807952033
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.604388779130935
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.073828757170699
    onset: 1.32
    duration: 1.6365485222550005
    rise: 0.6254597157054603
    off_axis_deg: 0.26113096533878055
    tremor: 0.005116056151903195
  - kind: pull
    direction: back
    magnitude: 2.951116359270972
    onset: 3.7565485222550006
    duration: 1.8567268545965634
    rise: 0.6110069045265601
    off_axis_deg: 17.13084812272961
    tremor: 0.005388119412406383
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-down
  object:
    shape: octagonal_prism
    mass: 0.08543122647145285
    friction: 0.9205980165718275
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 6.237964755539732
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.882364918777589
    onset: 1.32
    duration: 1.6581834504784374
    rise: 0.21427990239499042
    off_axis_deg: 11.875038199357455
    tremor: 0.02338349285706907
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.778183450478437
    duration: 1.436243537969766
    rise: 0.6008606004248754
    off_axis_deg: 16.477377207945565
    tremor: 0.006333733274781048
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-twist
  object:
    shape: octagonal_prism
    mass: 0.10749417046115975
    friction: 0.622626226547045
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.555758779896172
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -roll
    magnitude: 0.0222231783378172
    onset: 1.32
    duration: 1.1393462145929087
    rise: 0.34265018640331274
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.2593462145929086
    duration: 1.8022170281797023
    rise: 0.4324577196425099
    off_axis_deg: 7.22368010840283
    tremor: 0.011621983104138681
  label: sequence
  faults: []
- name: triangular_prism-back-0
  object:
    shape: triangular_prism
    mass: 0.13764404494150018
    friction: 0.9936341744672081
  sensor_noise: 1.5133915032864997
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.172665941621272
    onset: 0.5
    duration: 1.5899549375708522
    rise: 0.20196011399349756
    off_axis_deg: 2.78714574642426
    tremor: 0.0264002446182585
  label: back
  faults: []
- name: triangular_prism-back-1
  object:
    shape: triangular_prism
    mass: 0.2670742166246177
    friction: 1.148126644362233
  sensor_noise: 0.5554244468785551
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.981765039472385
    onset: 0.5
    duration: 1.9610914212414845
    rise: 0.7277623885268587
    off_axis_deg: 8.044327817429542
    tremor: 0.01968681587729268
  label: back
  faults: []
- name: triangular_prism-back-2
  object:
    shape: triangular_prism
    mass: 0.3826273675229574
    friction: 1.3407418814831775
  sensor_noise: 1.0264645788724687
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.1045470464131615
    onset: 0.5
    duration: 1.43079696742004
    rise: 0.4353709525605542
    off_axis_deg: 18.35938936900225
    tremor: 0.07040864329457286
  label: back
  faults: []
- name: triangular_prism-back-3
  object:
    shape: triangular_prism
    mass: 0.4651896990553904
    friction: 1.0974617951835475
  sensor_noise: 0.7439787059707554
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.507666585849567
    onset: 0.5
    duration: 1.756208688022137
    rise: 0.6264667627876497
    off_axis_deg: 13.496411931917374
    tremor: 0.005973968367743696
  label: back
  faults: []
- name: triangular_prism-back-4
  object:
    shape: triangular_prism
    mass: 0.16960554959259894
    friction: 0.9579680186817225
  sensor_noise: 1.0896904509153265
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.2499793086762678
    onset: 0.5
    duration: 1.578900026900964
    rise: 0.34535727634934255
    off_axis_deg: 18.443602672586287
    tremor: 0.05095601968613656
  label: back
  faults: []
- name: triangular_prism-back-5
  object:
    shape: triangular_prism
    mass: 0.12486415485522953
    friction: 1.1066834911437824
  sensor_noise: 0.7015061660457953
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7729393911482183
    onset: 0.5
    duration: 1.6043060920385388
    rise: 0.36313042586459376
    off_axis_deg: 16.86211548393368
    tremor: 0.07603777488728558
  label: back
  faults: []
- name: triangular_prism-back-6
  object:
    shape: triangular_prism
    mass: 0.2120078236532884
    friction: 1.3363512390967665
  sensor_noise: 1.9957523336536787
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.5005171319470465
    onset: 0.5
    duration: 1.541261527446029
    rise: 0.6535826757862089
    off_axis_deg: 0.7686568879343669
    tremor: 0.03381638351910745
  label: back
  faults: []
- name: triangular_prism-back-7
  object:
    shape: triangular_prism
    mass: 0.29755425091640264
    friction: 0.9378320335091834
  sensor_noise: 1.5242870647610114
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.201465736296591
    onset: 0.5
    duration: 1.6064518592394044
    rise: 0.4588844960403413
    off_axis_deg: 13.97749764677065
    tremor: 0.06274633088301275
  label: back
  faults: []
- name: triangular_prism-back-8
  object:
    shape: triangular_prism
    mass: 0.3333236185736703
    friction: 0.9504483958021349
  sensor_noise: 1.4497103020109239
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6220670597286833
    onset: 0.5
    duration: 1.5146128490625559
    rise: 0.3014820099091299
    off_axis_deg: 17.188622477575677
    tremor: 0.02539562418388739
  label: back
  faults: []
- name: triangular_prism-back-9
  object:
    shape: triangular_prism
    mass: 0.366954332256341
    friction: 0.7291357860813951
  sensor_noise: 0.8950493642451671
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.118289648953669
    onset: 0.5
    duration: 2.091549597407423
    rise: 0.6771808547376595
    off_axis_deg: 19.901023949877782
    tremor: 0.04559203111533375
  label: back
  faults: []
- name: triangular_prism-back-10
  object:
    shape: triangular_prism
    mass: 0.20910319953043904
    friction: 1.384759216767066
  sensor_noise: 1.5168425840073028
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.883176087777153
    onset: 0.5
    duration: 2.104743935671733
    rise: 0.7002228528429317
    off_axis_deg: 1.2756110727952041
    tremor: 0.035790858689672155
  label: back
  faults: []
- name: triangular_prism-back-11
  object:
    shape: triangular_prism
    mass: 0.46852630754422175
    friction: 0.8834228137012362
  sensor_noise: 1.456840067276408
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.778988360039025
    onset: 0.5
    duration: 1.9789569257739354
    rise: 0.5807364250268572
    off_axis_deg: 2.355480360735309
    tremor: 0.026865244989014183
  label: back
  faults: []
- name: triangular_prism-back-12
  object:
    shape: triangular_prism
    mass: 0.49055107202859977
    friction: 0.8976163093319692
  sensor_noise: 1.8574938807185488
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.4326535357250716
    onset: 0.5
    duration: 1.9681922586402094
    rise: 0.7028011217788797
    off_axis_deg: 3.5649173688386537
    tremor: 0.05027365152700318
  label: back
  faults: []
- name: triangular_prism-back-13
  object:
    shape: triangular_prism
    mass: 0.09903485314658728
    friction: 0.7828207395784672
  sensor_noise: 1.3921286426291533
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1841890021525394
    onset: 0.5
    duration: 1.7424229199267791
    rise: 0.2832659599151505
    off_axis_deg: 2.450918863893383
    tremor: 0.05196273210069543
  label: back
  faults: []
- name: triangular_prism-back-14
  object:
    shape: triangular_prism
    mass: 0.406496832334201
    friction: 0.8447137712575753
  sensor_noise: 1.1745565966081482
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.21916090027848
    onset: 0.5
    duration: 2.017497885670976
    rise: 0.7448719106787112
    off_axis_deg: 15.43600259747556
    tremor: 0.005056309963499039
  label: back
  faults: []
- name: triangular_prism-back-15
  object:
    shape: triangular_prism
    mass: 0.1587171677848621
    friction: 1.4901998050741867
  sensor_noise: 1.5395759334700219
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5597085944630598
    onset: 0.5
    duration: 1.5947604819625716
    rise: 0.2627214718823313
    off_axis_deg: 18.659854857694537
    tremor: 0.050290794552631746
  label: back
  faults: []
- name: triangular_prism-front-0
  object:
    shape: triangular_prism
    mass: 0.1777875618486559
    friction: 1.3844651130599104
  sensor_noise: 1.1186147039109142
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.929675925001818
    onset: 0.5
    duration: 1.4921318411418305
    rise: 0.4810605164287303
    off_axis_deg: 16.206132444815687
    tremor: 0.030591633233596215
  label: front
  faults: []
- name: triangular_prism-front-1
  object:
    shape: triangular_prism
    mass: 0.23451773709356366
    friction: 1.31682009092138
  sensor_noise: 1.3617936598069058
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.709300211163786
    onset: 0.5
    duration: 2.0028038163072353
    rise: 0.5763268117710881
    off_axis_deg: 16.0764956228711
    tremor: 0.0037074001853403616
  label: front
  faults: []
- name: triangular_prism-front-2
  object:
    shape: triangular_prism
    mass: 0.17149684499401519
    friction: 0.7919166869944456
  sensor_noise: 1.6527101834780333
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.9704651179762984
    onset: 0.5
    duration: 1.966953693259806
    rise: 0.7222075477457521
    off_axis_deg: 19.52868818671909
    tremor: 0.0018635977247282564
  label: front
  faults: []
- name: triangular_prism-front-3
  object:
    shape: triangular_prism
    mass: 0.28292992005360573
    friction: 0.8305210496563709
  sensor_noise: 1.4603723097471164
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5039618348806734
    onset: 0.5
    duration: 1.5342486242667488
    rise: 0.5386629532446132
    off_axis_deg: 15.432954970150714
    tremor: 0.045695363676449205
  label: front
  faults: []
- name: triangular_prism-front-4
  object:
    shape: triangular_prism
    mass: 0.4782143226837226
    friction: 0.9475896896081871
  sensor_noise: 1.6339748463358046
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.713097969908169
    onset: 0.5
    duration: 1.8346196521871718
    rise: 0.6649651564506414
    off_axis_deg: 8.523665455580609
    tremor: 0.06780808671438722
  label: front
  faults: []
- name: triangular_prism-front-5
  object:
    shape: triangular_prism
    mass: 0.3795861536438392
    friction: 1.2621760626604586
  sensor_noise: 0.9838189246417474
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.5244443501048068
    onset: 0.5
    duration: 1.4123365492532847
    rise: 0.4839143212548625
    off_axis_deg: 16.22400745867756
    tremor: 0.01954448601160717
  label: front
  faults: []
- name: triangular_prism-front-6
  object:
    shape: triangular_prism
    mass: 0.12649290403913976
    friction: 1.1313366482424683
  sensor_noise: 0.9246555340077203
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.518833478718392
    onset: 0.5
    duration: 1.7328515452913984
    rise: 0.6699629780306864
    off_axis_deg: 10.158643093543692
    tremor: 0.07970465050958352
  label: front
  faults: []
- name: triangular_prism-front-7
  object:
    shape: triangular_prism
    mass: 0.34896949187040976
    friction: 0.795540985092439
  sensor_noise: 0.6162108193639809
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.7125257273651076
    onset: 0.5
    duration: 1.515068099236385
    rise: 0.4090716274446436
    off_axis_deg: 12.586273523931204
    tremor: 0.002369170043276414
  label: front
  faults: []
- name: triangular_prism-front-8
  object:
    shape: triangular_prism
    mass: 0.3670384380032623
    friction: 0.6570816578089097
  sensor_noise: 0.5006030275809689
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.672161933912213
    onset: 0.5
    duration: 1.722995685132242
    rise: 0.38848987828957837
    off_axis_deg: 16.324080314440877
    tremor: 0.05789397354830821
  label: front
  faults: []
- name: triangular_prism-front-9
  object:
    shape: triangular_prism
    mass: 0.4677960927798183
    friction: 1.2581530899039308
  sensor_noise: 1.8997355006610068
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.9555760781375038
    onset: 0.5
    duration: 1.8368277902737475
    rise: 0.45174822049901553
    off_axis_deg: 6.1493248737233035
    tremor: 0.0701216458451176
  label: front
  faults: []
- name: triangular_prism-front-10
  object:
    shape: triangular_prism
    mass: 0.133946456610961
    friction: 1.106624474105057
  sensor_noise: 1.4541805454713017
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.031404855701527
    onset: 0.5
    duration: 1.102181925621032
    rise: 0.214458267286932
    off_axis_deg: 8.421874611235447
    tremor: 0.05828603654041513
  label: front
  faults: []
- name: triangular_prism-front-11
  object:
    shape: triangular_prism
    mass: 0.3594744269063432
    friction: 1.022691740855802
  sensor_noise: 1.877046730281716
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.413951625573276
    onset: 0.5
    duration: 2.168738756752183
    rise: 0.7701120005133222
    off_axis_deg: 1.921366985910431
    tremor: 0.046959517827091776
  label: front
  faults: []
- name: triangular_prism-front-12
  object:
    shape: triangular_prism
    mass: 0.24292431121095054
    friction: 1.4220841900892984
  sensor_noise: 0.5042703165671502
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.383930055900349
    onset: 0.5
    duration: 1.7362655859361962
    rise: 0.6900893035814903
    off_axis_deg: 12.542785960483233
    tremor: 0.07968122286560943
  label: front
  faults: []
- name: triangular_prism-front-13
  object:
    shape: triangular_prism
    mass: 0.26779679185825783
    friction: 1.022377542609168
  sensor_noise: 1.186401542268003
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.150066546889711
    onset: 0.5
    duration: 1.8286110804645608
    rise: 0.6004716559472394
    off_axis_deg: 7.453997854449876
    tremor: 0.04425704509179805
  label: front
  faults: []
- name: triangular_prism-front-14
  object:
    shape: triangular_prism
    mass: 0.09824506150265419
    friction: 0.9977234965775242
  sensor_noise: 0.9507377531094041
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.3417937437342253
    onset: 0.5
    duration: 1.6963751041678143
    rise: 0.4651694037898599
    off_axis_deg: 4.610131046940731
    tremor: 0.052717272000619174
  label: front
  faults: []
- name: triangular_prism-front-15
  object:
    shape: triangular_prism
    mass: 0.3571623448829348
    friction: 1.227534160587787
  sensor_noise: 0.5877990077908998
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5441101020558525
    onset: 0.5
    duration: 1.8266622812996116
    rise: 0.7269236966520121
    off_axis_deg: 8.478362694636552
    tremor: 0.053205480351689295
  label: front
  faults: []
- name: triangular_prism-up-0
  object:
    shape: triangular_prism
    mass: 0.441646320962737
    friction: 0.6803661935040295
  sensor_noise: 0.6112501948297853
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.353783935366606
    onset: 0.5
    duration: 1.606281022079193
    rise: 0.2225548280001857
    off_axis_deg: 0.9039151162558245
    tremor: 0.0792189907890942
  label: up
  faults: []
- name: triangular_prism-up-1
  object:
    shape: triangular_prism
    mass: 0.22121495312756956
    friction: 1.1854244908310836
  sensor_noise: 1.7911650286553187
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.6631507263002896
    onset: 0.5
    duration: 1.1360270777431227
    rise: 0.3285197468969261
    off_axis_deg: 13.52694497339466
    tremor: 0.01122942002193879
  label: up
  faults: []
- name: triangular_prism-up-2
  object:
    shape: triangular_prism
    mass: 0.19314921787801104
    friction: 0.7343216143199162
  sensor_noise: 0.534598191759901
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.744437414956753
    onset: 0.5
    duration: 1.7918865441359775
    rise: 0.7397162649363997
    off_axis_deg: 0.058798834339590655
    tremor: 0.04285751780309829
  label: up
  faults: []
- name: triangular_prism-up-3
  object:
    shape: triangular_prism
    mass: 0.26347080412432994
    friction: 0.7149898597969769
  sensor_noise: 0.7832223214170025
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.3789901645025933
    onset: 0.5
    duration: 1.9186433558126101
    rise: 0.6566947362743609
    off_axis_deg: 12.633896054150277
    tremor: 0.047541668058118394
  label: up
  faults: []
- name: triangular_prism-up-4
  object:
    shape: triangular_prism
    mass: 0.0675833044918817
    friction: 0.9585340975154235
  sensor_noise: 0.503930428259478
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.947993673310934
    onset: 0.5
    duration: 1.94139858786701
    rise: 0.7657882164721617
    off_axis_deg: 1.0788999147296097
    tremor: 0.053707235696266765
  label: up
  faults: []
- name: triangular_prism-up-5
  object:
    shape: triangular_prism
    mass: 0.34623097144470116
    friction: 0.5404504961274266
  sensor_noise: 0.5931704892808964
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.0908594829260942
    onset: 0.5
    duration: 1.1140077234933061
    rise: 0.2446990006849585
    off_axis_deg: 4.14785632584975
    tremor: 0.008548530997299162
  label: up
  faults: []
- name: triangular_prism-up-6
  object:
    shape: triangular_prism
    mass: 0.19891164583051418
    friction: 0.9430732949183505
  sensor_noise: 0.773124334991692
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.178368100274273
    onset: 0.5
    duration: 1.9138027137321656
    rise: 0.7285276486969892
    off_axis_deg: 2.780710624121787
    tremor: 0.06070315692333694
  label: up
  faults: []
- name: triangular_prism-up-7
  object:
    shape: triangular_prism
    mass: 0.06491232282404567
    friction: 0.8314396722062994
  sensor_noise: 0.6494673147066796
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.29960650330528
    onset: 0.5
    duration: 1.2261068467256508
    rise: 0.373819792674548
    off_axis_deg: 13.269623817705128
    tremor: 0.04615742540352243
  label: up
  faults: []
- name: triangular_prism-up-8
  object:
    shape: triangular_prism
    mass: 0.1856447634689049
    friction: 0.5363452980017227
  sensor_noise: 0.7107236125192623
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.285677964372227
    onset: 0.5
    duration: 1.7535824999057492
    rise: 0.7283225680413441
    off_axis_deg: 6.045971776883794
    tremor: 0.04931984979373329
  label: up
  faults: []
- name: triangular_prism-up-9
  object:
    shape: triangular_prism
    mass: 0.4946986989105794
    friction: 1.090976691585957
  sensor_noise: 0.8768241626835958
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.5005772997746187
    onset: 0.5
    duration: 1.8426690522461224
    rise: 0.3986785456115003
    off_axis_deg: 12.919715480649337
    tremor: 0.013421628314695892
  label: up
  faults: []
- name: triangular_prism-up-10
  object:
    shape: triangular_prism
    mass: 0.27069761830666966
    friction: 1.0806161345708865
  sensor_noise: 0.7599954056607741
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.8692792965338554
    onset: 0.5
    duration: 1.2518302155166183
    rise: 0.3699298703377236
    off_axis_deg: 16.029346663500238
    tremor: 0.032706427882829216
  label: up
  faults: []
- name: triangular_prism-up-11
  object:
    shape: triangular_prism
    mass: 0.31765878532084246
    friction: 1.3964711206841507
  sensor_noise: 0.8700400307982171
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.8615979210005524
    onset: 0.5
    duration: 2.0282249144523092
    rise: 0.6422231871303317
    off_axis_deg: 5.182966112258047
    tremor: 0.03602476859142251
  label: up
  faults: []
- name: triangular_prism-up-12
  object:
    shape: triangular_prism
    mass: 0.11531522979165774
    friction: 0.7601956177117523
  sensor_noise: 1.6600821244097457
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.8870048986571213
    onset: 0.5
    duration: 1.389481340796551
    rise: 0.26861127842881494
    off_axis_deg: 17.507123430552102
    tremor: 0.05020050422642818
  label: up
  faults: []
- name: triangular_prism-up-13
  object:
    shape: triangular_prism
    mass: 0.43675800000624
    friction: 0.7145848889165223
  sensor_noise: 1.873125024777329
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.8918732701616432
    onset: 0.5
    duration: 1.7488879474383237
    rise: 0.26804303029707166
    off_axis_deg: 16.379117275960912
    tremor: 0.04985060784864829
  label: up
  faults: []
- name: triangular_prism-up-14
  object:
    shape: triangular_prism
    mass: 0.22574026187815843
    friction: 0.8030442198702109
  sensor_noise: 1.1775865966509382
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.3480054906510555
    onset: 0.5
    duration: 1.637135526228123
    rise: 0.6365222513775717
    off_axis_deg: 18.162021469234432
    tremor: 0.05147401514887845
  label: up
  faults: []
- name: triangular_prism-up-15
  object:
    shape: triangular_prism
    mass: 0.14962504595462084
    friction: 1.3351173449881535
  sensor_noise: 1.398211122547571
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.3030832236784686
    onset: 0.5
    duration: 1.3329556519055161
    rise: 0.3851403304130988
    off_axis_deg: 16.985212923581336
    tremor: 0.050252262487451904
  label: up
  faults: []
- name: triangular_prism-down-0
  object:
    shape: triangular_prism
    mass: 0.09539623095686597
    friction: 0.5256445308195103
  sensor_noise: 0.6523118027942207
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.195785161198492
    onset: 0.5
    duration: 1.4869940031554705
    rise: 0.49837968835552854
    off_axis_deg: 9.712570849730149
    tremor: 0.021638779258806532
  label: down
  faults: []
- name: triangular_prism-down-1
  object:
    shape: triangular_prism
    mass: 0.13908602246120594
    friction: 1.1164422396045588
  sensor_noise: 1.4556150859588504
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.387652526053554
    onset: 0.5
    duration: 1.9466920354905342
    rise: 0.6347545060570409
    off_axis_deg: 19.025097763175303
    tremor: 0.05876970462415543
  label: down
  faults: []
- name: triangular_prism-down-2
  object:
    shape: triangular_prism
    mass: 0.48802601459612277
    friction: 1.4169101959882733
  sensor_noise: 1.7514518458781323
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1301761849909537
    onset: 0.5
    duration: 1.682189718284461
    rise: 0.7819367463086375
    off_axis_deg: 15.501666944478265
    tremor: 0.07662914981792425
  label: down
  faults: []
- name: triangular_prism-down-3
  object:
    shape: triangular_prism
    mass: 0.3061548524730951
    friction: 1.0225850592417887
  sensor_noise: 0.6686969643750156
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.24782094141382
    onset: 0.5
    duration: 1.5377443437244795
    rise: 0.6471784822877223
    off_axis_deg: 19.170758788263708
    tremor: 0.025580210374053322
  label: down
  faults: []
- name: triangular_prism-down-4
  object:
    shape: triangular_prism
    mass: 0.2536334761528784
    friction: 0.6951344414233096
  sensor_noise: 0.7712294472353245
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.0513138811167733
    onset: 0.5
    duration: 1.7014515422637633
    rise: 0.29062442894838053
    off_axis_deg: 7.1417146862698155
    tremor: 0.02333006670465462
  label: down
  faults: []
- name: triangular_prism-down-5
  object:
    shape: triangular_prism
    mass: 0.08921366432322952
    friction: 0.5650152841093504
  sensor_noise: 1.3158846958763206
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.284966183664606
    onset: 0.5
    duration: 1.7885481210080918
    rise: 0.623207803800697
    off_axis_deg: 10.731481907069039
    tremor: 0.0006480972362247162
  label: down
  faults: []
- name: triangular_prism-down-6
  object:
    shape: triangular_prism
    mass: 0.4721575174178024
    friction: 1.3929469938540944
  sensor_noise: 0.771885250781231
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.1086420559652765
    onset: 0.5
    duration: 1.4987725568519128
    rise: 0.226707461246055
    off_axis_deg: 15.881338960533016
    tremor: 0.06604791116764389
  label: down
  faults: []
- name: triangular_prism-down-7
  object:
    shape: triangular_prism
    mass: 0.4135812980016123
    friction: 1.4814925506137642
  sensor_noise: 1.0115455570475702
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.926604983006921
    onset: 0.5
    duration: 1.6844528200027402
    rise: 0.7398235060622629
    off_axis_deg: 12.690189702699586
    tremor: 0.03548326622205654
  label: down
  faults: []
- name: triangular_prism-down-8
  object:
    shape: triangular_prism
    mass: 0.44231201747232046
    friction: 0.9511528878030825
  sensor_noise: 1.9610134221852715
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.777830121427652
    onset: 0.5
    duration: 1.4194350149812691
    rise: 0.565302931112334
    off_axis_deg: 13.44800743404307
    tremor: 0.015273992447713516
  label: down
  faults: []
- name: triangular_prism-down-9
  object:
    shape: triangular_prism
    mass: 0.07400256395599283
    friction: 1.3256096369630046
  sensor_noise: 1.8053233771049024
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.993743674526125
    onset: 0.5
    duration: 1.8918012877635215
    rise: 0.6084722823247497
    off_axis_deg: 18.4370857231445
    tremor: 0.039359277144626184
  label: down
  faults: []
- name: triangular_prism-down-10
  object:
    shape: triangular_prism
    mass: 0.09530365256947984
    friction: 0.7455948486194042
  sensor_noise: 0.7230283834730871
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.8355158251439803
    onset: 0.5
    duration: 1.9110605692366496
    rise: 0.661292569261825
    off_axis_deg: 3.3890719997323826
    tremor: 0.025497145095722564
  label: down
  faults: []
- name: triangular_prism-down-11
  object:
    shape: triangular_prism
    mass: 0.18464900415313573
    friction: 1.1834570104006468
  sensor_noise: 0.9889455806332266
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.62141120549791
    onset: 0.5
    duration: 1.7693711863174506
    rise: 0.3417837172627973
    off_axis_deg: 9.209362393293425
    tremor: 0.019935794989042143
  label: down
  faults: []
- name: triangular_prism-down-12
  object:
    shape: triangular_prism
    mass: 0.4253999842091683
    friction: 0.8960254882038571
  sensor_noise: 0.9997766187155102
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.957808265107555
    onset: 0.5
    duration: 1.4334430477135882
    rise: 0.28191251232164005
    off_axis_deg: 18.728807163911455
    tremor: 0.041901246235160436
  label: down
  faults: []
- name: triangular_prism-down-13
  object:
    shape: triangular_prism
    mass: 0.4006042870835285
    friction: 0.7917717357634263
  sensor_noise: 1.534324243076227
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.75015019083448
    onset: 0.5
    duration: 1.9986463141136388
    rise: 0.5846259820816997
    off_axis_deg: 5.2397274803526965
    tremor: 0.01688035056619022
  label: down
  faults: []
- name: triangular_prism-down-14
  object:
    shape: triangular_prism
    mass: 0.14443039466381524
    friction: 1.3267315413924998
  sensor_noise: 1.6406814280761248
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.652534340580729
    onset: 0.5
    duration: 1.7002203957745339
    rise: 0.767128633600048
    off_axis_deg: 17.261756115543744
    tremor: 0.02565289453275508
  label: down
  faults: []
- name: triangular_prism-down-15
  object:
    shape: triangular_prism
    mass: 0.3013294804170874
    friction: 0.8883352351965919
  sensor_noise: 1.8323922525169893
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.281647339434645
    onset: 0.5
    duration: 1.6331364453934076
    rise: 0.3276031187269642
    off_axis_deg: 12.761353031711087
    tremor: 0.0052157351988330715
  label: down
  faults: []
- name: triangular_prism-joint_grasp-0
  object:
    shape: triangular_prism
    mass: 0.0779658274707214
    friction: 0.9483728187197457
  sensor_noise: 1.4089012081634853
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3724962168458741
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06920161125681079
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-1
  object:
    shape: triangular_prism
    mass: 0.13823713918793457
    friction: 0.889868389798908
  sensor_noise: 1.04956527661047
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4585903335647431
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02264848309422713
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-2
  object:
    shape: triangular_prism
    mass: 0.2662026799727836
    friction: 1.152252773829603
  sensor_noise: 1.2501578528530777
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.14555269374555393
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06431561646539065
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-3
  object:
    shape: triangular_prism
    mass: 0.4269259329111413
    friction: 0.6688990750151788
  sensor_noise: 1.141534047603925
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3969358122448118
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.021442002193948977
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-4
  object:
    shape: triangular_prism
    mass: 0.4000589914398384
    friction: 0.7540412669537855
  sensor_noise: 1.5664980612147321
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22918115921006554
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07633904491926105
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-5
  object:
    shape: triangular_prism
    mass: 0.302364031794954
    friction: 1.0064083851173757
  sensor_noise: 1.9165412365690448
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1469155219568443
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07511319017200739
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-6
  object:
    shape: triangular_prism
    mass: 0.06905206097181851
    friction: 0.9680559485423501
  sensor_noise: 1.5051840987609402
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3502882874117673
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.044826573561653024
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-7
  object:
    shape: triangular_prism
    mass: 0.21709025228960954
    friction: 1.16191361369181
  sensor_noise: 1.5807191509427687
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17468920241672026
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08727412810808752
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-8
  object:
    shape: triangular_prism
    mass: 0.29250947573545066
    friction: 0.8358272197574583
  sensor_noise: 1.0339546591630933
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1963441647829837
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06913462514431412
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-9
  object:
    shape: triangular_prism
    mass: 0.11266174469760003
    friction: 0.6542447781503251
  sensor_noise: 1.7780169370494776
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3254657161871497
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07201378654520306
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-10
  object:
    shape: triangular_prism
    mass: 0.4687840099345804
    friction: 1.1101413096564974
  sensor_noise: 1.0705321475222052
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4781143334036433
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04837204140575513
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-11
  object:
    shape: triangular_prism
    mass: 0.38949945582880485
    friction: 0.8477833611792629
  sensor_noise: 1.3980676866253479
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4421333594863679
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.085307131782596
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-12
  object:
    shape: triangular_prism
    mass: 0.39266694067504854
    friction: 0.8113688657802958
  sensor_noise: 1.7651602702108307
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.39772898460940964
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06000101586930558
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-13
  object:
    shape: triangular_prism
    mass: 0.3316241839412192
    friction: 1.4546215520288008
  sensor_noise: 1.303455543640716
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3578402171929198
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02377093978422252
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-14
  object:
    shape: triangular_prism
    mass: 0.09449273133456806
    friction: 0.5718672992109084
  sensor_noise: 0.7919761107360901
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3459659082131179
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06560439418019877
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-15
  object:
    shape: triangular_prism
    mass: 0.49452887379196947
    friction: 0.8170633237519687
  sensor_noise: 1.5955383078572787
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.37199336150628903
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06570417624759739
  label: joint_grasp
  faults: []
- name: triangular_prism-twist-0
  object:
    shape: triangular_prism
    mass: 0.2523888598988614
    friction: 1.3698736867643526
  sensor_noise: 0.6007574103916362
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.039147158383583056
    onset: 0.5
    duration: 1.3641939260195606
    rise: 0.5124212264805531
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-1
  object:
    shape: triangular_prism
    mass: 0.2859927999979124
    friction: 0.8379671380218103
  sensor_noise: 0.677813966819095
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.024372640355759
    onset: 0.5
    duration: 1.4489392075164602
    rise: 0.5392537200057554
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-2
  object:
    shape: triangular_prism
    mass: 0.3807363529339104
    friction: 0.560261823755904
  sensor_noise: 1.7369441870299764
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03313815834960829
    onset: 0.5
    duration: 1.0390952399723863
    rise: 0.38749961876568645
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-3
  object:
    shape: triangular_prism
    mass: 0.3830171775609348
    friction: 1.1683938421339084
  sensor_noise: 1.9537510120768273
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.012029240785817777
    onset: 0.5
    duration: 1.359802225905586
    rise: 0.4374062298517127
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-4
  object:
    shape: triangular_prism
    mass: 0.18987189233038465
    friction: 0.9131140804859041
  sensor_noise: 1.0882213027621344
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.011498291130967125
    onset: 0.5
    duration: 1.3329528754222288
    rise: 0.36790921318869985
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-5
  object:
    shape: triangular_prism
    mass: 0.3396726000319303
    friction: 1.4429793176253134
  sensor_noise: 1.617986144564482
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03415184188579958
    onset: 0.5
    duration: 1.7526542393148652
    rise: 0.5666839273196922
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-6
  object:
    shape: triangular_prism
    mass: 0.15967610561344964
    friction: 0.6309726634419268
  sensor_noise: 1.323224302223771
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.029890068513795554
    onset: 0.5
    duration: 1.0518020310769074
    rise: 0.2330031758363357
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-7
  object:
    shape: triangular_prism
    mass: 0.23675933301061053
    friction: 1.0880585269170293
  sensor_noise: 1.7871703606451883
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.019754617980596925
    onset: 0.5
    duration: 1.3736221930289758
    rise: 0.24294162568008743
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-8
  object:
    shape: triangular_prism
    mass: 0.13127667465175447
    friction: 1.0147571017949506
  sensor_noise: 1.5351270997269686
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.02809096700951927
    onset: 0.5
    duration: 1.0381922541276292
    rise: 0.36679801068608325
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-9
  object:
    shape: triangular_prism
    mass: 0.2486103214104587
    friction: 0.7210345122418003
  sensor_noise: 1.2580945411104416
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.02236178434932231
    onset: 0.5
    duration: 1.066727166253218
    rise: 0.3135531084510467
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-10
  object:
    shape: triangular_prism
    mass: 0.4052897735020168
    friction: 0.9843008338506309
  sensor_noise: 1.1387025132773205
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.014017932673887332
    onset: 0.5
    duration: 1.4464604681824538
    rise: 0.4502337689065149
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-11
  object:
    shape: triangular_prism
    mass: 0.3166111534708246
    friction: 0.9831839309088017
  sensor_noise: 1.6837072871070222
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.025092568060899538
    onset: 0.5
    duration: 1.3487824815524299
    rise: 0.5894322238349358
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-12
  object:
    shape: triangular_prism
    mass: 0.313216669488796
    friction: 1.4737132565987894
  sensor_noise: 0.7456237254400369
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03260643993491201
    onset: 0.5
    duration: 1.0056638977612176
    rise: 0.23294165460959673
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-13
  object:
    shape: triangular_prism
    mass: 0.30977297781194674
    friction: 0.9055066039537152
  sensor_noise: 0.7552648758917087
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.01487070741156898
    onset: 0.5
    duration: 1.218026165953517
    rise: 0.34514724770558086
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-14
  object:
    shape: triangular_prism
    mass: 0.39792154587763934
    friction: 0.8590671005247561
  sensor_noise: 1.116017686972088
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.02334823051536712
    onset: 0.5
    duration: 1.1533779761658112
    rise: 0.5155268973057969
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-15
  object:
    shape: triangular_prism
    mass: 0.46348934415467463
    friction: 1.1650246694627764
  sensor_noise: 0.6337986068071055
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03617781022194813
    onset: 0.5
    duration: 1.0264709429717775
    rise: 0.2725082104909095
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-bump-0
  object:
    shape: triangular_prism
    mass: 0.42874838182845615
    friction: 0.6477542735647772
  sensor_noise: 0.609327707540775
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.192397915530032
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-1
  object:
    shape: triangular_prism
    mass: 0.2825549873477
    friction: 0.8696166052486217
  sensor_noise: 0.5791580731978175
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.475088909069596
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-2
  object:
    shape: triangular_prism
    mass: 0.3270807648792819
    friction: 1.3160128324630032
  sensor_noise: 1.8599157180071795
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.186334296618941
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-3
  object:
    shape: triangular_prism
    mass: 0.29232603114921274
    friction: 0.5291247986802102
  sensor_noise: 0.5866982220027526
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.2557760160726845
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-4
  object:
    shape: triangular_prism
    mass: 0.4149244570762136
    friction: 0.5449593958292066
  sensor_noise: 1.0424857235132992
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 5.439337208615565
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-5
  object:
    shape: triangular_prism
    mass: 0.22493844940130214
    friction: 1.3372220195990523
  sensor_noise: 0.5549723915143392
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.328717107860115
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-6
  object:
    shape: triangular_prism
    mass: 0.21710304407006892
    friction: 1.4728967407025504
  sensor_noise: 0.5983428774395858
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.034237139252074
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-7
  object:
    shape: triangular_prism
    mass: 0.4869159630610833
    friction: 1.4955758882039412
  sensor_noise: 0.8633566757260306
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.907864269779006
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-8
  object:
    shape: triangular_prism
    mass: 0.48890311634951245
    friction: 0.9612836811907798
  sensor_noise: 1.5265388155447457
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 4.627809400710108
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-9
  object:
    shape: triangular_prism
    mass: 0.2132945701546078
    friction: 1.4793625847457008
  sensor_noise: 1.8199119344459462
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.663293011342471
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-10
  object:
    shape: triangular_prism
    mass: 0.28477530727701506
    friction: 1.0398391616734037
  sensor_noise: 1.7313464475723557
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 8.187942360327373
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-11
  object:
    shape: triangular_prism
    mass: 0.4864562444383974
    friction: 0.7872891346237157
  sensor_noise: 1.325721052136372
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 6.0879890227305395
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-12
  object:
    shape: triangular_prism
    mass: 0.166088456503805
    friction: 0.6462272424945795
  sensor_noise: 0.588585631153506
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.154989160859597
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-13
  object:
    shape: triangular_prism
    mass: 0.20455178462391738
    friction: 0.8778964210586828
  sensor_noise: 1.1168858886576043
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.61961893349495
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-14
  object:
    shape: triangular_prism
    mass: 0.24512040740427388
    friction: 1.3861050285227337
  sensor_noise: 1.4470706128209723
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 6.784015322863683
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-15
  object:
    shape: triangular_prism
    mass: 0.48291541763844226
    friction: 0.8636545735323679
  sensor_noise: 1.5835207099183821
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 4.50980845689466
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-insist-0
  object:
    shape: triangular_prism
    mass: 0.08837665343387727
    friction: 1.098430252514326
  sensor_noise: 1.0213258352095884
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.18013624797195
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.865414497083123
    tremor: 0.0012728776129743659
    rate: 8.62536033267423
  label: back
  faults: []
- name: triangular_prism-insist-1
  object:
    shape: triangular_prism
    mass: 0.39579141415069735
    friction: 1.4437676169024811
  sensor_noise: 1.8801695772238791
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.7356182809166265
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.15090900296136
    tremor: 0.022748248450238276
    rate: 2.4329447547285437
  label: back
  faults: []
- name: triangular_prism-insist-2
  object:
    shape: triangular_prism
    mass: 0.09774526689879515
    friction: 1.0128778662359417
  sensor_noise: 1.8662133457353918
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.983100127844706
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.09182499319342
    tremor: 0.07552677529335886
    rate: 4.854880232958683
  label: back
  faults: []
- name: triangular_prism-insist-3
  object:
    shape: triangular_prism
    mass: 0.4100223048012633
    friction: 1.3352432660637703
  sensor_noise: 0.8227831856103196
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.7191171576277835
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.985462301963325
    tremor: 0.029075799415428795
    rate: 3.502925567893665
  label: back
  faults: []
- name: triangular_prism-insist-4
  object:
    shape: triangular_prism
    mass: 0.4916598067665919
    friction: 1.414315349396971
  sensor_noise: 1.263582245962004
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.205130383650137
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.130994315667094
    tremor: 0.03371396288585115
    rate: 6.70133043071332
  label: back
  faults: []
- name: triangular_prism-insist-5
  object:
    shape: triangular_prism
    mass: 0.390518920393401
    friction: 0.534295496783825
  sensor_noise: 1.7147983130379718
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.763122503071592
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.3696839191646744
    tremor: 0.02172712516584781
    rate: 7.122884170790196
  label: back
  faults: []
- name: triangular_prism-insist-6
  object:
    shape: triangular_prism
    mass: 0.449962973753355
    friction: 1.0911776213713804
  sensor_noise: 0.9200310281463757
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.664980006477844
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.510444133977969
    tremor: 0.07348932366804191
    rate: 3.363667972729889
  label: back
  faults: []
- name: triangular_prism-insist-7
  object:
    shape: triangular_prism
    mass: 0.15845061220299325
    friction: 0.9038533768493014
  sensor_noise: 0.6660811078865485
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.764801435135986
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.86480417267582
    tremor: 0.057865705796966725
    rate: 2.225595899601065
  label: back
  faults: []
- name: triangular_prism-insist-8
  object:
    shape: triangular_prism
    mass: 0.49951629522538415
    friction: 1.3560603471234836
  sensor_noise: 1.033366032996018
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.446517912980887
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.2929026939268
    tremor: 0.053339438178554605
    rate: 2.8731938371287304
  label: back
  faults: []
- name: triangular_prism-insist-9
  object:
    shape: triangular_prism
    mass: 0.2531102738258595
    friction: 1.2466307769950804
  sensor_noise: 1.9329828873619466
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.803922745128906
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.874043333902603
    tremor: 0.05910311239230422
    rate: 4.788982194489836
  label: back
  faults: []
- name: triangular_prism-insist-10
  object:
    shape: triangular_prism
    mass: 0.23831816401680872
    friction: 1.1908466289752937
  sensor_noise: 1.4276021352866963
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.656951752188917
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.4115052258836642
    tremor: 0.03131694127090262
    rate: 3.8907220058152108
  label: back
  faults: []
- name: triangular_prism-insist-11
  object:
    shape: triangular_prism
    mass: 0.30890153239643
    friction: 1.284040889930914
  sensor_noise: 1.727395385249788
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.277789709867134
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.8460312769599594
    tremor: 0.07522114006381317
    rate: 9.055862064158852
  label: back
  faults: []
- name: triangular_prism-insist-12
  object:
    shape: triangular_prism
    mass: 0.17695656069642507
    friction: 1.4840312675742091
  sensor_noise: 1.7511212536446765
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.647470586080586
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.8260946917724454
    tremor: 0.0005219389818885922
    rate: 2.604941972566576
  label: back
  faults: []
- name: triangular_prism-insist-13
  object:
    shape: triangular_prism
    mass: 0.3289904464982566
    friction: 0.8621473904463332
  sensor_noise: 1.6322580675227107
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.224395754341502
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.714535899335601
    tremor: 0.0528580823013779
    rate: 2.035107129877349
  label: back
  faults: []
- name: triangular_prism-insist-14
  object:
    shape: triangular_prism
    mass: 0.11092012223219444
    friction: 0.8990643778863558
  sensor_noise: 0.7836467603746877
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.900511839201962
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.917881385668174
    tremor: 0.06789504085006724
    rate: 7.564917612813032
  label: back
  faults: []
- name: triangular_prism-insist-15
  object:
    shape: triangular_prism
    mass: 0.4570808082817616
    friction: 1.4816046597647987
  sensor_noise: 0.7780859447201087
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.0808845998412515
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.5094765295041555
    tremor: 0.03298041192874544
    rate: 7.353048396566921
  label: back
  faults: []
- name: triangular_prism-approach-0
  object:
    shape: triangular_prism
    mass: 0.4248618753783211
    friction: 1.3100712221318922
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.906845155532492
    displacement:
    - 0.2526458512008623
    - -0.1821708917495638
    - -0.02097031979438787
    turn_deg:
    - 5.585202135523852
    - 25.320915026730926
    - -29.95698853706621
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.442252499293092
    onset: 2.1163253176124357
    duration: 1.5774936472364582
    rise: 0.4113968911825917
    off_axis_deg: 11.739930566110075
    tremor: 0.04415948282735378
  label: approach
  faults: []
- name: triangular_prism-approach-1
  object:
    shape: triangular_prism
    mass: 0.09543248359047785
    friction: 0.7591580927514955
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.948383108034487
    displacement:
    - 0.33762483800497717
    - -0.4697197879013189
    - 0.027647441992924217
    turn_deg:
    - -3.8177357819529676
    - 24.684609276384396
    - -88.42617653479512
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.896292439926405
    onset: 2.0556009706854765
    duration: 1.4608858599817234
    rise: 0.4387455930915948
    off_axis_deg: 10.756201951892947
    tremor: 0.05431110593284886
  label: approach
  faults: []
- name: triangular_prism-approach-2
  object:
    shape: triangular_prism
    mass: 0.49678460112500894
    friction: 1.1712976457361348
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7433683217246768
    displacement:
    - 0.21451568607255214
    - -0.05485550673193612
    - 0.05165923157944131
    turn_deg:
    - -9.791591117655539
    - -11.221618908017813
    - -40.50321544055419
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.054642234602548
    onset: 2.0502666396866145
    duration: 1.1531301044216264
    rise: 0.26313824416941534
    off_axis_deg: 6.5359099338605
    tremor: 0.003420058323582067
  label: approach
  faults: []
- name: triangular_prism-approach-3
  object:
    shape: triangular_prism
    mass: 0.4424551813113931
    friction: 1.4652232931800648
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1483785029633342
    displacement:
    - 0.37226805236720173
    - -0.3968990563816343
    - -0.17709114300423967
    turn_deg:
    - -11.26150237544907
    - 1.8630325337575635
    - 15.088511149913344
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.347432894639185
    onset: 2.0675736432527563
    duration: 2.2763183435592462
    rise: 0.7917560590197907
    off_axis_deg: 16.048591370389826
    tremor: 0.0724177054191993
  label: approach
  faults: []
- name: triangular_prism-approach-4
  object:
    shape: triangular_prism
    mass: 0.24316858288020898
    friction: 0.7751303746719982
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7720914147868364
    displacement:
    - -0.12721401453138506
    - 0.1490375373839151
    - -0.07957079880253408
    turn_deg:
    - -5.531710671788265
    - 8.144857815189042
    - 56.427917332350034
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.2694723452385333
    onset: 1.2725435395562847
    duration: 1.7046856514876438
    rise: 0.40128679007243784
    off_axis_deg: 14.723058940905425
    tremor: 0.014073444295875186
  label: approach
  faults: []
- name: triangular_prism-approach-5
  object:
    shape: triangular_prism
    mass: 0.3094258777151276
    friction: 1.291163290327248
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9804052659708695
    displacement:
    - 0.2764998824565814
    - 0.07564860011188439
    - -0.11590596103060022
    turn_deg:
    - 0.163593220427622
    - -1.0321185235777612
    - -87.7104604489114
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0826902297969565
    onset: 2.4553569247795357
    duration: 1.3568192675276516
    rise: 0.22827915932832443
    off_axis_deg: 18.88307330901761
    tremor: 0.0008526813109408593
  label: approach
  faults: []
- name: triangular_prism-approach-6
  object:
    shape: triangular_prism
    mass: 0.2539535653476085
    friction: 1.1137197477333707
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1533581254335397
    displacement:
    - 0.016680727605529813
    - -0.39124191408011544
    - 0.40426033473340744
    turn_deg:
    - 16.966762164604955
    - -22.663560014952868
    - -78.24632559634324
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.4538674451936444
    duration: 2.071783282041305
    rise: 0.6270051206827938
    off_axis_deg: 8.569886286920369
    tremor: 0.060730124435410614
  label: approach
  faults: []
- name: triangular_prism-approach-7
  object:
    shape: triangular_prism
    mass: 0.46510367213573744
    friction: 0.9486286380641548
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9133030693075809
    displacement:
    - 0.2772408070920337
    - 0.03185073575336535
    - 0.33489619306693685
    turn_deg:
    - -21.902412594917745
    - -1.3471985698350715
    - 39.16713111842975
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7558900658634493
    onset: 2.291448217564015
    duration: 1.1858870715613379
    rise: 0.3449918122836312
    off_axis_deg: 4.077811263126707
    tremor: 0.004842225390003829
  label: approach
  faults: []
- name: triangular_prism-approach-8
  object:
    shape: triangular_prism
    mass: 0.30513232477792385
    friction: 0.6540659256794321
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.813619581837206
    displacement:
    - -0.07802975820818436
    - 0.3556272184731058
    - 0.06868438554853444
    turn_deg:
    - -5.4810635282562385
    - 12.38657904239564
    - 6.074934712900301
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.21925315363634
    onset: 1.7258160651407126
    duration: 1.5261343160219534
    rise: 0.656165539573683
    off_axis_deg: 6.801773469868979
    tremor: 0.0632125479990349
  label: approach
  faults: []
- name: triangular_prism-approach-9
  object:
    shape: triangular_prism
    mass: 0.3048780866905405
    friction: 0.7903511449715223
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1560742315728298
    displacement:
    - -0.07754829471630577
    - -0.4322626771962213
    - 0.2935203147096238
    turn_deg:
    - 10.909258388809222
    - -15.792742134616283
    - 28.869743871206524
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.843781079673321
    onset: 2.5569821681685743
    duration: 1.3166493553807792
    rise: 0.2112487785511734
    off_axis_deg: 0.20922715639092093
    tremor: 0.04579251787558243
  label: approach
  faults: []
- name: triangular_prism-approach-10
  object:
    shape: triangular_prism
    mass: 0.4176235127438337
    friction: 0.7105682617197338
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.5815830982414016
    displacement:
    - -0.08316148790585634
    - 0.08803119783370919
    - 0.18098991025199607
    turn_deg:
    - -25.51877382339588
    - -15.17172492871291
    - 17.72119442727974
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.96271576430539
    onset: 1.5682795969503314
    duration: 1.5154692489315282
    rise: 0.6978667566822851
    off_axis_deg: 15.14714017942171
    tremor: 0.023226283741248955
  label: approach
  faults: []
- name: triangular_prism-approach-11
  object:
    shape: triangular_prism
    mass: 0.16926091307514463
    friction: 0.9115982997489752
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.103461052027705
    displacement:
    - -0.5476980076775592
    - 0.046250089373566394
    - 0.08578667578377783
    turn_deg:
    - -17.967267417320315
    - 20.936483721078897
    - -30.2342831965721
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.184798397232958
    onset: 1.9980966633654706
    duration: 1.6813184818809463
    rise: 0.32840570864779556
    off_axis_deg: 8.016907790855093
    tremor: 0.05943436348807159
  label: approach
  faults: []
- name: triangular_prism-approach-12
  object:
    shape: triangular_prism
    mass: 0.44757401437352495
    friction: 0.9634617810485236
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9820598131587572
    displacement:
    - 0.26297686879938226
    - -0.39794538772406846
    - -0.020403198042663037
    turn_deg:
    - 0.09793856475451061
    - 7.750982830514375
    - -23.865745073728917
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.7964802796089945
    onset: 1.9708133367621965
    duration: 2.095202159381819
    rise: 0.7387766047612341
    off_axis_deg: 3.560992277874584
    tremor: 0.010123091813041211
  label: approach
  faults: []
- name: triangular_prism-approach-13
  object:
    shape: triangular_prism
    mass: 0.4109111324185941
    friction: 0.5705547255931853
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2246917645382471
    displacement:
    - 0.4614787542685436
    - 0.1684691487686464
    - 0.07927131786755914
    turn_deg:
    - -14.64320979487455
    - -6.728748736304458
    - -11.636443234915674
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.956971900443335
    onset: 1.7552367326916505
    duration: 1.4973711674810537
    rise: 0.6657870535943039
    off_axis_deg: 10.456926677034152
    tremor: 0.07736738209600232
  label: approach
  faults: []
- name: triangular_prism-approach-14
  object:
    shape: triangular_prism
    mass: 0.14544569328013063
    friction: 1.30360076093254
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9186193852881269
    displacement:
    - -0.450781659998058
    - 0.2588169962286986
    - 0.24149926053359255
    turn_deg:
    - 5.924010210784332
    - -5.3755081220891086
    - 47.536006388865985
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4069478706435703
    onset: 2.0788865416283673
    duration: 2.2262494722661685
    rise: 0.7309644240794244
    off_axis_deg: 3.4548665701581593
    tremor: 0.030438305545013488
  label: approach
  faults: []
- name: triangular_prism-approach-15
  object:
    shape: triangular_prism
    mass: 0.39588829010236354
    friction: 0.8634021009863442
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9473095192677317
    displacement:
    - -0.21776463733599102
    - -0.27718950400940945
    - 0.049486473756098916
    turn_deg:
    - 7.192959507718349
    - -18.885415201805188
    - -74.83951182725991
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.626356402042424
    onset: 1.8819077668405817
    duration: 1.6939877319980816
    rise: 0.6938259856674355
    off_axis_deg: 0.4221368558992178
    tremor: 0.028055548161598817
  label: approach
  faults: []
- name: triangular_prism-sequence-front-up
  object:
    shape: triangular_prism
    mass: 0.25142848516581917
    friction: 0.5154727736018746
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.3058344982001673
    onset: 0.5
    duration: 1.6524639307287652
    rise: 0.25134989212890535
    off_axis_deg: 4.395393769507361
    tremor: 0.027397473968423586
  - kind: pull
    direction: up
    magnitude: 3.242245600995045
    onset: 2.952463930728765
    duration: 1.72276810827097
    rise: 0.5904849380872808
    off_axis_deg: 12.436414458541257
    tremor: 0.056333645945246195
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.475232038999735
    duration: 1.7296318444406418
    rise: 0.7791235672672034
    off_axis_deg: 16.15187615659188
    tremor: 0.04749947584936828
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-down
  object:
    shape: triangular_prism
    mass: 0.22976678867879746
    friction: 0.7012595122870103
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.284587721260763
    onset: 0.5
    duration: 1.6788884950013534
    rise: 0.2000287688141999
    off_axis_deg: 7.001816283813136
    tremor: 0.03354423481719421
  - kind: pull
    direction: down
    magnitude: 1.1482939525956612
    onset: 2.978888495001353
    duration: 1.4401075969205226
    rise: 0.46736006078646936
    off_axis_deg: 2.709506136931934
    tremor: 0.00618954411424145
  - kind: pull
    direction: back
    magnitude: 4.62605811706587
    onset: 5.218996091921876
    duration: 1.8370133161926452
    rise: 0.599753304307884
    off_axis_deg: 5.810107405822631
    tremor: 0.011748642527083969
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-twist
  object:
    shape: triangular_prism
    mass: 0.21477831589170798
    friction: 0.7978310852773893
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.045408576781975
    onset: 0.5
    duration: 1.711566458528797
    rise: 0.4064919628292162
    off_axis_deg: 13.708810749649674
    tremor: 0.01330124436520011
  - kind: torque
    axis: -yaw
    magnitude: 0.027866784581726797
    onset: 3.0115664585287973
    duration: 1.56833756792941
    rise: 0.3960155295257233
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.720383219735194
    onset: 5.379904026458207
    duration: 1.166280940156852
    rise: 0.23710023829783877
    off_axis_deg: 14.071622011272893
    tremor: 0.03997796270250206
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-bump
  object:
    shape: triangular_prism
    mass: 0.1761468297425659
    friction: 1.070017635516815
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.177129810002663
    onset: 0.5
    duration: 1.4307378841808949
    rise: 0.3340137331435361
    off_axis_deg: 9.746882276853599
    tremor: 0.0007777205797819332
  - kind: impulse
    direction: up
    magnitude: 7.032524552473149
    onset: 2.730737884180895
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.474366224091602
    onset: 3.5507378841808954
    duration: 1.7365919607744313
    rise: 0.475909570512934
    off_axis_deg: 11.108581429836306
    tremor: 0.04549063281488908
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-front
  object:
    shape: triangular_prism
    mass: 0.18555159974924346
    friction: 1.0362113557607544
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.9652584119733505
    onset: 0.5
    duration: 1.8681048891867114
    rise: 0.6274344365599374
    off_axis_deg: 2.318704278225876
    tremor: 0.024855039739518504
  - kind: pull
    direction: front
    magnitude: 2.413327820498297
    onset: 3.1681048891867114
    duration: 2.053269657015806
    rise: 0.7886462307379456
    off_axis_deg: 1.633901424224522
    tremor: 0.008280025843989102
  - kind: pull
    direction: back
    magnitude: 4.841254999491815
    onset: 6.021374546202517
    duration: 1.3750524770750803
    rise: 0.31777906739323264
    off_axis_deg: 9.114028839710928
    tremor: 0.0626805282216641
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-down
  object:
    shape: triangular_prism
    mass: 0.2112645407003989
    friction: 1.0414579244533786
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.546514182228117
    onset: 0.5
    duration: 1.7408542821328403
    rise: 0.2695502108361868
    off_axis_deg: 0.5318013039065095
    tremor: 0.05190314090115122
  - kind: pull
    direction: down
    magnitude: 4.773153479435689
    onset: 3.04085428213284
    duration: 1.9799113956071503
    rise: 0.6715931930363843
    off_axis_deg: 0.19333150323361803
    tremor: 0.0525577954019063
  - kind: pull
    direction: back
    magnitude: 4.972984422505169
    onset: 5.82076567773999
    duration: 1.5424108370547953
    rise: 0.3450639826603057
    off_axis_deg: 1.6871112883860029
    tremor: 0.033709356492450146
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-twist
  object:
    shape: triangular_prism
    mass: 0.11559795511727555
    friction: 0.5626440759751529
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.713652991071559
    onset: 0.5
    duration: 1.7347844302850812
    rise: 0.3258377522797208
    off_axis_deg: 11.090996787722524
    tremor: 0.05251809523085207
  - kind: torque
    axis: pitch
    magnitude: 0.02323230443137891
    onset: 3.0347844302850815
    duration: 1.4050097351298547
    rise: 0.22960858451479504
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.5004022914167745
    onset: 5.239794165414936
    duration: 1.756002346740996
    rise: 0.4821805942295552
    off_axis_deg: 10.538402266744857
    tremor: 0.054820237854284144
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-bump
  object:
    shape: triangular_prism
    mass: 0.4200203836466236
    friction: 1.2889536004837332
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.6240751975228362
    onset: 0.5
    duration: 1.2433847400529432
    rise: 0.3493441870757168
    off_axis_deg: 5.31306322210259
    tremor: 0.03956066671494957
  - kind: impulse
    direction: left
    magnitude: 8.35988552496216
    onset: 2.543384740052943
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.68961471893059
    onset: 3.3633847400529433
    duration: 1.8155027088864828
    rise: 0.7064406026056873
    off_axis_deg: 13.432691683406508
    tremor: 0.03151664702978744
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-front
  object:
    shape: triangular_prism
    mass: 0.2809935533502365
    friction: 0.7781838770831196
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.729380011389683
    onset: 0.5
    duration: 1.7462938997970252
    rise: 0.4816991969172038
    off_axis_deg: 18.924702362437085
    tremor: 0.009734368236048683
  - kind: pull
    direction: front
    magnitude: 1.8173456073573804
    onset: 3.046293899797025
    duration: 1.668524301106338
    rise: 0.2483046517059091
    off_axis_deg: 4.269702826298198
    tremor: 0.0706678381486515
  - kind: pull
    direction: back
    magnitude: 4.544032527128359
    onset: 5.514818200903362
    duration: 1.4317905676873366
    rise: 0.35096247094784594
    off_axis_deg: 9.196294842103693
    tremor: 0.045981419858365395
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-up
  object:
    shape: triangular_prism
    mass: 0.11943240202881332
    friction: 0.509428613415201
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.7500047233666973
    onset: 0.5
    duration: 1.6595864855962286
    rise: 0.7234067616313151
    off_axis_deg: 5.604556338562777
    tremor: 0.05095660831004004
  - kind: pull
    direction: up
    magnitude: 1.8403670414661781
    onset: 2.959586485596229
    duration: 1.980391605117143
    rise: 0.4971241225214878
    off_axis_deg: 7.235439208890513
    tremor: 0.006348162089451348
  - kind: pull
    direction: back
    magnitude: 4.32264034385466
    onset: 5.739978090713372
    duration: 1.971905193941158
    rise: 0.5566138953720092
    off_axis_deg: 1.4479319299423388
    tremor: 0.07970648634934036
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-twist
  object:
    shape: triangular_prism
    mass: 0.1996384130714871
    friction: 1.1686550724247518
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.9183431028910665
    onset: 0.5
    duration: 1.7742959686073374
    rise: 0.6620527678658603
    off_axis_deg: 13.626001016040254
    tremor: 0.011559900201614806
  - kind: torque
    axis: pitch
    magnitude: 0.035920268598477224
    onset: 3.0742959686073377
    duration: 1.3815771068124945
    rise: 0.5988915401710075
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.255873075419832
    duration: 1.3173713340559976
    rise: 0.2344587631757566
    off_axis_deg: 10.377158474576987
    tremor: 0.0799973870808074
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-bump
  object:
    shape: triangular_prism
    mass: 0.1607701252452304
    friction: 1.2793516412344392
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.475839984468314
    onset: 0.5
    duration: 1.9194973982900314
    rise: 0.507350136979428
    off_axis_deg: 1.2141220987886392
    tremor: 0.00010454189853046359
  - kind: impulse
    direction: front
    magnitude: 6.867502486635988
    onset: 3.2194973982900317
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.039497398290032
    duration: 1.9235025516886892
    rise: 0.5055338535370792
    off_axis_deg: 13.850538001940665
    tremor: 0.07731795609113418
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-front
  object:
    shape: triangular_prism
    mass: 0.1338278559926678
    friction: 1.0208879530195434
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03478007299933442
    onset: 0.5
    duration: 1.4945793517175465
    rise: 0.5550680484492643
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.088551578972867
    onset: 2.7945793517175463
    duration: 1.8308427022402927
    rise: 0.6915022054915549
    off_axis_deg: 12.584981712382268
    tremor: 0.038420340767097876
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.425422053957839
    duration: 1.6432039052160359
    rise: 0.7113950137776621
    off_axis_deg: 14.089771016004818
    tremor: 0.05902676563865604
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-up
  object:
    shape: triangular_prism
    mass: 0.05244903450629928
    friction: 1.26861141161632
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.022152546310241605
    onset: 0.5
    duration: 1.5863276168660572
    rise: 0.5929855802386121
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.131603913946474
    onset: 2.8863276168660574
    duration: 1.9353648740319231
    rise: 0.5277591161245834
    off_axis_deg: 16.068808111197594
    tremor: 0.0766180257578084
  - kind: pull
    direction: back
    magnitude: 2.259448280243613
    onset: 5.62169249089798
    duration: 1.3890293722439861
    rise: 0.4041085635472068
    off_axis_deg: 8.287341567515279
    tremor: 0.07846229259125691
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-down
  object:
    shape: triangular_prism
    mass: 0.49295316877386763
    friction: 0.718713830423315
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.02584396977167714
    onset: 0.5
    duration: 1.314165127147699
    rise: 0.3550926531972304
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.4742280450412353
    onset: 2.6141651271476993
    duration: 1.7496030102515459
    rise: 0.515290525645259
    off_axis_deg: 15.958596944811509
    tremor: 0.06615025945312533
  - kind: pull
    direction: back
    magnitude: 3.5116314915822917
    onset: 5.163768137399245
    duration: 1.5075577576808334
    rise: 0.6657685433742577
    off_axis_deg: 10.796880024708596
    tremor: 0.014808198422978683
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-bump
  object:
    shape: triangular_prism
    mass: 0.1062800141869106
    friction: 1.3598129745553573
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.016045326712451874
    onset: 0.5
    duration: 1.490209071447488
    rise: 0.32192453557341016
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: front
    magnitude: 6.917753958408355
    onset: 2.790209071447488
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.610209071447488
    duration: 2.0362456365667247
    rise: 0.6236877462827981
    off_axis_deg: 13.96264367430678
    tremor: 0.04839648446336486
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-front
  object:
    shape: triangular_prism
    mass: 0.11817851592529274
    friction: 0.7597794318393593
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.812385662177855
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.0326633558829226
    onset: 1.32
    duration: 1.640548878249064
    rise: 0.6659823247962295
    off_axis_deg: 4.469789882439907
    tremor: 0.03740474563699646
  - kind: pull
    direction: back
    magnitude: 2.909931489640122
    onset: 3.7605488782490637
    duration: 1.9133932371150384
    rise: 0.46825393939835175
    off_axis_deg: 17.419679313485815
    tremor: 0.03403525368440306
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-up
  object:
    shape: triangular_prism
    mass: 0.48399034371823235
    friction: 0.725573405195408
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 8.966048948911734
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.0240511651115107
    onset: 1.32
    duration: 1.2424134616229674
    rise: 0.26291508595877444
    off_axis_deg: 4.92181475192718
    tremor: 0.0716836154836155
  - kind: pull
    direction: back
    magnitude: 3.690383622878047
    onset: 3.3624134616229675
    duration: 1.641317750870248
    rise: 0.4365309452441833
    off_axis_deg: 1.1271074105937307
    tremor: 0.007172584663940524
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-down
  object:
    shape: triangular_prism
    mass: 0.40663916066978617
    friction: 1.3969580781333528
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.756363932519987
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.7651766941040448
    onset: 1.32
    duration: 1.3201141137906545
    rise: 0.48887773391494693
    off_axis_deg: 14.83213391045038
    tremor: 0.05463332189398859
  - kind: pull
    direction: back
    magnitude: 2.199264444672837
    onset: 3.4401141137906546
    duration: 1.2689265805325185
    rise: 0.36605995969663285
    off_axis_deg: 6.412469017757994
    tremor: 0.040105239396967314
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-twist
  object:
    shape: triangular_prism
    mass: 0.4027970939964331
    friction: 1.0180635937652491
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.168784349335014
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -pitch
    magnitude: 0.029626219940819994
    onset: 1.32
    duration: 1.306896227438254
    rise: 0.478041941620401
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.5419913628868067
    onset: 3.426896227438254
    duration: 1.5632906024079911
    rise: 0.6071277603251549
    off_axis_deg: 1.2879337525416812
    tremor: 0.035148986951960594
  label: sequence
  faults: []
- name: sphere-back-0
  object:
    shape: sphere
    mass: 0.14886346052406088
    friction: 0.7239676939081731
  sensor_noise: 1.874796575791371
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.3235666073262449
    onset: 0.5
    duration: 2.167082782847273
    rise: 0.7564108107782666
    off_axis_deg: 3.2732327152738994
    tremor: 0.03654962696123407
  label: back
  faults: []
- name: sphere-back-1
  object:
    shape: sphere
    mass: 0.3779768909241433
    friction: 0.97099724501462
  sensor_noise: 0.6182139735822926
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.39541774702806
    onset: 0.5
    duration: 1.770169797099666
    rise: 0.47793781744441477
    off_axis_deg: 4.523024531638981
    tremor: 0.05642649798443901
  label: back
  faults: []
- name: sphere-back-2
  object:
    shape: sphere
    mass: 0.3198505755982967
    friction: 1.3360016045606438
  sensor_noise: 0.7249597446499868
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7688382105393456
    onset: 0.5
    duration: 1.4769968506052793
    rise: 0.3659180139420476
    off_axis_deg: 12.016664315778595
    tremor: 0.06351815428414968
  label: back
  faults: []
- name: sphere-back-3
  object:
    shape: sphere
    mass: 0.4970591003426223
    friction: 0.7635085108037112
  sensor_noise: 0.8774800564305572
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.913447154255904
    onset: 0.5
    duration: 1.676443460138766
    rise: 0.5140430728185887
    off_axis_deg: 6.192633335822912
    tremor: 0.06679536673433525
  label: back
  faults: []
- name: sphere-back-4
  object:
    shape: sphere
    mass: 0.380210816430683
    friction: 0.6377233469528063
  sensor_noise: 1.8517845801325235
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.5348296013076541
    onset: 0.5
    duration: 1.450402836473796
    rise: 0.3401733483750843
    off_axis_deg: 6.565539260348232
    tremor: 0.061483494080191346
  label: back
  faults: []
- name: sphere-back-5
  object:
    shape: sphere
    mass: 0.3494864070318667
    friction: 0.7537513636602667
  sensor_noise: 1.6596495178925572
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.478161072641588
    onset: 0.5
    duration: 1.5408920761603215
    rise: 0.588437463786597
    off_axis_deg: 12.604173547296524
    tremor: 0.0694492038355411
  label: back
  faults: []
- name: sphere-back-6
  object:
    shape: sphere
    mass: 0.11704307940659148
    friction: 0.638652595993676
  sensor_noise: 1.5624650272887568
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.378592608393248
    onset: 0.5
    duration: 1.8705032283565548
    rise: 0.7262224856510766
    off_axis_deg: 17.88250152554798
    tremor: 0.04690175892116386
  label: back
  faults: []
- name: sphere-back-7
  object:
    shape: sphere
    mass: 0.22262496182185826
    friction: 1.2525874484500552
  sensor_noise: 1.049685963047211
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9547384102859313
    onset: 0.5
    duration: 1.4027495385027517
    rise: 0.48267536192255933
    off_axis_deg: 11.277966755316879
    tremor: 0.013154826568238756
  label: back
  faults: []
- name: sphere-back-8
  object:
    shape: sphere
    mass: 0.13158817220494695
    friction: 1.0386539099638363
  sensor_noise: 1.1755762223894082
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.99781596006829
    onset: 0.5
    duration: 1.8474970123373404
    rise: 0.5063412493845565
    off_axis_deg: 14.576559527405342
    tremor: 0.07939156933194091
  label: back
  faults: []
- name: sphere-back-9
  object:
    shape: sphere
    mass: 0.06515686242463373
    friction: 0.5341819303928592
  sensor_noise: 0.7673278847045271
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.136326464663183
    onset: 0.5
    duration: 2.1664810480055534
    rise: 0.7542244195344165
    off_axis_deg: 4.104641142451935
    tremor: 0.07880560803793117
  label: back
  faults: []
- name: sphere-back-10
  object:
    shape: sphere
    mass: 0.21705599036106943
    friction: 1.3830360558437125
  sensor_noise: 1.3207633360066864
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.3954038756056213
    onset: 0.5
    duration: 1.2631855382571506
    rise: 0.23171278661292538
    off_axis_deg: 17.393974184626877
    tremor: 0.07522361342408673
  label: back
  faults: []
- name: sphere-back-11
  object:
    shape: sphere
    mass: 0.27952525136055223
    friction: 0.6059277457723103
  sensor_noise: 0.7031248800404919
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.787316405532297
    onset: 0.5
    duration: 2.0808797932267065
    rise: 0.6915640777477705
    off_axis_deg: 5.322443331721294
    tremor: 0.04592913860817261
  label: back
  faults: []
- name: sphere-back-12
  object:
    shape: sphere
    mass: 0.1357681457571937
    friction: 0.9934497977493517
  sensor_noise: 0.8187054185497394
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.8648102539302536
    onset: 0.5
    duration: 1.7473733710570831
    rise: 0.7723439298523163
    off_axis_deg: 11.855797461268162
    tremor: 0.05443404456885076
  label: back
  faults: []
- name: sphere-back-13
  object:
    shape: sphere
    mass: 0.2694074541836098
    friction: 0.89050179878753
  sensor_noise: 1.7323516428459926
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.196178201102052
    onset: 0.5
    duration: 1.440538578492471
    rise: 0.4979694040521684
    off_axis_deg: 5.033177833825753
    tremor: 0.07535260184421652
  label: back
  faults: []
- name: sphere-back-14
  object:
    shape: sphere
    mass: 0.46412383810155683
    friction: 1.439492227584001
  sensor_noise: 0.5724659963548221
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4545052811217043
    onset: 0.5
    duration: 2.2010613140006736
    rise: 0.7697066934151373
    off_axis_deg: 3.812362987072455
    tremor: 0.020694615418104724
  label: back
  faults: []
- name: sphere-back-15
  object:
    shape: sphere
    mass: 0.3548708929040671
    friction: 0.6177907502022587
  sensor_noise: 1.6955191531738343
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3982570568374
    onset: 0.5
    duration: 2.2843435848928824
    rise: 0.7914998816652932
    off_axis_deg: 15.561341543015988
    tremor: 0.03950862637400656
  label: back
  faults: []
- name: sphere-front-0
  object:
    shape: sphere
    mass: 0.3103767308067467
    friction: 1.4679375896536737
  sensor_noise: 0.8809444798610082
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7782138614739784
    onset: 0.5
    duration: 1.5768509135936628
    rise: 0.5695263808833536
    off_axis_deg: 12.796918110114888
    tremor: 0.018251413251591988
  label: front
  faults: []
- name: sphere-front-1
  object:
    shape: sphere
    mass: 0.25194064919204956
    friction: 0.9528897532451178
  sensor_noise: 0.6992123848177461
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.8616499471722534
    onset: 0.5
    duration: 1.6350046377173915
    rise: 0.42281385919247955
    off_axis_deg: 1.4653778029573727
    tremor: 0.059599843172666665
  label: front
  faults: []
- name: sphere-front-2
  object:
    shape: sphere
    mass: 0.3533770585923359
    friction: 1.1314965046521805
  sensor_noise: 0.9364231658802245
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7605224995747917
    onset: 0.5
    duration: 1.7597075039353383
    rise: 0.27165709856008924
    off_axis_deg: 2.2400455285830323
    tremor: 0.006345472740564136
  label: front
  faults: []
- name: sphere-front-3
  object:
    shape: sphere
    mass: 0.1617923783714216
    friction: 1.0078845413720268
  sensor_noise: 0.6447072764859467
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.212392209772343
    onset: 0.5
    duration: 1.8636952797306714
    rise: 0.6817102360190969
    off_axis_deg: 13.350889331350357
    tremor: 0.012255738790569239
  label: front
  faults: []
- name: sphere-front-4
  object:
    shape: sphere
    mass: 0.09858675283071078
    friction: 0.8596209112938067
  sensor_noise: 1.9059053468036702
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.415268868940666
    onset: 0.5
    duration: 2.0584837784691246
    rise: 0.6797674278335721
    off_axis_deg: 9.712202425975391
    tremor: 0.04961469403520072
  label: front
  faults: []
- name: sphere-front-5
  object:
    shape: sphere
    mass: 0.20702750314763402
    friction: 0.7177142553481208
  sensor_noise: 1.3137107470107483
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.419768341030217
    onset: 0.5
    duration: 1.4753023761808237
    rise: 0.4731592490055769
    off_axis_deg: 17.963240389206334
    tremor: 0.011635067304771382
  label: front
  faults: []
- name: sphere-front-6
  object:
    shape: sphere
    mass: 0.33344461466901826
    friction: 1.3293523020876323
  sensor_noise: 1.4543349366469394
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.845781566049277
    onset: 0.5
    duration: 1.7481327677291987
    rise: 0.4590395031049352
    off_axis_deg: 9.738918540481867
    tremor: 0.0706341481301203
  label: front
  faults: []
- name: sphere-front-7
  object:
    shape: sphere
    mass: 0.4699480754896328
    friction: 1.1477973471819647
  sensor_noise: 0.6536900726895144
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4308898885561514
    onset: 0.5
    duration: 1.6405325342087496
    rise: 0.7707980291938326
    off_axis_deg: 2.9658684958831416
    tremor: 0.02827201793495875
  label: front
  faults: []
- name: sphere-front-8
  object:
    shape: sphere
    mass: 0.47852655284390005
    friction: 1.2566627955826002
  sensor_noise: 1.497975329356419
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.92185996713535
    onset: 0.5
    duration: 1.5811172985112107
    rise: 0.5730656096449429
    off_axis_deg: 12.315079346150151
    tremor: 0.011688815337297456
  label: front
  faults: []
- name: sphere-front-9
  object:
    shape: sphere
    mass: 0.4158954469780517
    friction: 1.3350685395806
  sensor_noise: 1.4957804226752005
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.414434063763832
    onset: 0.5
    duration: 1.4847693091887886
    rise: 0.5638013981327006
    off_axis_deg: 15.870774542467279
    tremor: 0.047750080082878295
  label: front
  faults: []
- name: sphere-front-10
  object:
    shape: sphere
    mass: 0.17464804618179688
    friction: 0.9282611900673393
  sensor_noise: 1.1237039127308697
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.894532533085233
    onset: 0.5
    duration: 1.7215808853344483
    rise: 0.7684984980039815
    off_axis_deg: 2.5590744827195167
    tremor: 0.05605173183168832
  label: front
  faults: []
- name: sphere-front-11
  object:
    shape: sphere
    mass: 0.23431445224312292
    friction: 0.9269993691870472
  sensor_noise: 1.068377602770888
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.192134655908834
    onset: 0.5
    duration: 1.8824128629908432
    rise: 0.405861020307287
    off_axis_deg: 7.315951362172339
    tremor: 0.024715457485884267
  label: front
  faults: []
- name: sphere-front-12
  object:
    shape: sphere
    mass: 0.1191725569697492
    friction: 0.9043683594077743
  sensor_noise: 0.8703988051724998
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.0271821915868182
    onset: 0.5
    duration: 1.2744974895732148
    rise: 0.3453032735728167
    off_axis_deg: 2.17816173216707
    tremor: 0.03504018964788468
  label: front
  faults: []
- name: sphere-front-13
  object:
    shape: sphere
    mass: 0.050542795250506006
    friction: 1.248353039720231
  sensor_noise: 0.9293691981122499
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.810297909116515
    onset: 0.5
    duration: 1.5819248208211025
    rise: 0.5512888702282069
    off_axis_deg: 1.130513435150995
    tremor: 0.07583694059765456
  label: front
  faults: []
- name: sphere-front-14
  object:
    shape: sphere
    mass: 0.43917000586070104
    friction: 1.212888441925573
  sensor_noise: 1.4690006012513308
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.35516032907309
    onset: 0.5
    duration: 1.3210135554192475
    rise: 0.2939711216508065
    off_axis_deg: 3.28700500373992
    tremor: 0.05346361061944086
  label: front
  faults: []
- name: sphere-front-15
  object:
    shape: sphere
    mass: 0.08295651958024186
    friction: 0.7031469034771861
  sensor_noise: 1.769162696400477
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.1856525153175927
    onset: 0.5
    duration: 1.7376327370975884
    rise: 0.61070352614834
    off_axis_deg: 18.06671526818206
    tremor: 0.02196625109595919
  label: front
  faults: []
- name: sphere-up-0
  object:
    shape: sphere
    mass: 0.28384680200716483
    friction: 1.2152076950549893
  sensor_noise: 0.9963748104094816
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.240738199753975
    onset: 0.5
    duration: 1.5271464427227237
    rise: 0.32383341678667565
    off_axis_deg: 19.006367034718302
    tremor: 0.0363555519290451
  label: up
  faults: []
- name: sphere-up-1
  object:
    shape: sphere
    mass: 0.13740182876098964
    friction: 1.4326023707936844
  sensor_noise: 1.1060368286319393
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.0612423923152492
    onset: 0.5
    duration: 1.2715098030727758
    rise: 0.46701224849446704
    off_axis_deg: 19.37591417686252
    tremor: 0.0005700263441026099
  label: up
  faults: []
- name: sphere-up-2
  object:
    shape: sphere
    mass: 0.17625653199075036
    friction: 0.5679884690642941
  sensor_noise: 0.7660980993800444
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.506822687130115
    onset: 0.5
    duration: 1.9311719429053258
    rise: 0.5082985000332324
    off_axis_deg: 4.139717972017434
    tremor: 0.008499709775085141
  label: up
  faults: []
- name: sphere-up-3
  object:
    shape: sphere
    mass: 0.3655060423545469
    friction: 1.4890665801785405
  sensor_noise: 1.9701866456750359
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.2241986075853526
    onset: 0.5
    duration: 1.6512594588416556
    rise: 0.34223319769736116
    off_axis_deg: 14.93042525457171
    tremor: 0.028020421462889245
  label: up
  faults: []
- name: sphere-up-4
  object:
    shape: sphere
    mass: 0.2774933441800074
    friction: 0.7311865239241282
  sensor_noise: 1.013260777005347
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.6143166004408416
    onset: 0.5
    duration: 2.025679564920533
    rise: 0.669848747029842
    off_axis_deg: 13.553968437301673
    tremor: 0.061259054797401104
  label: up
  faults: []
- name: sphere-up-5
  object:
    shape: sphere
    mass: 0.3182972908764376
    friction: 0.9225128926059735
  sensor_noise: 0.6997936234699357
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.7520065615298765
    onset: 0.5
    duration: 1.3397079706980677
    rise: 0.2799681673127999
    off_axis_deg: 3.5361287884879866
    tremor: 0.017355521650946795
  label: up
  faults: []
- name: sphere-up-6
  object:
    shape: sphere
    mass: 0.4907835202185696
    friction: 0.7819306481219505
  sensor_noise: 1.2046588331595522
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.321539532920169
    onset: 0.5
    duration: 1.871331742282697
    rise: 0.7402038269143303
    off_axis_deg: 14.880667439233237
    tremor: 0.04324725271481771
  label: up
  faults: []
- name: sphere-up-7
  object:
    shape: sphere
    mass: 0.38537740482467847
    friction: 0.6354192651991449
  sensor_noise: 1.1812571278937722
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.3952279874201632
    onset: 0.5
    duration: 1.6255084077220907
    rise: 0.7694300153618792
    off_axis_deg: 7.966949487382808
    tremor: 0.03923689450830619
  label: up
  faults: []
- name: sphere-up-8
  object:
    shape: sphere
    mass: 0.45752707182539604
    friction: 1.4668636687410568
  sensor_noise: 1.9203832058263997
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.588055694018722
    onset: 0.5
    duration: 1.3797513705554603
    rise: 0.47295289228323556
    off_axis_deg: 13.899371802738703
    tremor: 0.018930004881706885
  label: up
  faults: []
- name: sphere-up-9
  object:
    shape: sphere
    mass: 0.22949307416265446
    friction: 0.5411464119248378
  sensor_noise: 1.4936481961586157
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.6428789864023603
    onset: 0.5
    duration: 2.055667677530878
    rise: 0.5806528963804525
    off_axis_deg: 11.967350134806548
    tremor: 0.07194714389215671
  label: up
  faults: []
- name: sphere-up-10
  object:
    shape: sphere
    mass: 0.08623920545868446
    friction: 0.8140683981295426
  sensor_noise: 1.4818249309531117
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.277458641108256
    onset: 0.5
    duration: 1.6022047435016
    rise: 0.5776935269957411
    off_axis_deg: 15.07466365674154
    tremor: 0.021724981659904427
  label: up
  faults: []
- name: sphere-up-11
  object:
    shape: sphere
    mass: 0.1337443067091483
    friction: 0.8531949241111715
  sensor_noise: 1.7358677984384503
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.2663218571153028
    onset: 0.5
    duration: 1.7689391539786876
    rise: 0.7466675436068073
    off_axis_deg: 18.189197827927714
    tremor: 0.008051722333142487
  label: up
  faults: []
- name: sphere-up-12
  object:
    shape: sphere
    mass: 0.11006011585075227
    friction: 1.4899227633238046
  sensor_noise: 1.489301828816149
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.160192879574753
    onset: 0.5
    duration: 1.7905321769021745
    rise: 0.5164256489791985
    off_axis_deg: 14.019459574431899
    tremor: 0.06485937591228148
  label: up
  faults: []
- name: sphere-up-13
  object:
    shape: sphere
    mass: 0.29398058135995303
    friction: 1.3666679165264837
  sensor_noise: 1.3586407870902817
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.7504575225025483
    onset: 0.5
    duration: 1.6117547370460161
    rise: 0.20719347820978967
    off_axis_deg: 5.265972624427329
    tremor: 0.009809319385856208
  label: up
  faults: []
- name: sphere-up-14
  object:
    shape: sphere
    mass: 0.20840372852974542
    friction: 1.3719112163113794
  sensor_noise: 1.4117943271760223
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.384315550746544
    onset: 0.5
    duration: 1.8921994148688075
    rise: 0.6659823635097921
    off_axis_deg: 1.884634954252784
    tremor: 0.060161471483189136
  label: up
  faults: []
- name: sphere-up-15
  object:
    shape: sphere
    mass: 0.08618101500155881
    friction: 1.004794116185693
  sensor_noise: 0.5315434722909793
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.802822877593824
    onset: 0.5
    duration: 1.2941189317802702
    rise: 0.21046672468993516
    off_axis_deg: 6.571020329590298
    tremor: 0.041617406505428764
  label: up
  faults: []
- name: sphere-down-0
  object:
    shape: sphere
    mass: 0.19793722224192978
    friction: 1.4508966145463968
  sensor_noise: 1.7637362244501098
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.94299343239009
    onset: 0.5
    duration: 1.4298113105634729
    rise: 0.41078453850034763
    off_axis_deg: 16.881338082547693
    tremor: 0.06738515295550884
  label: down
  faults: []
- name: sphere-down-1
  object:
    shape: sphere
    mass: 0.09491613446807326
    friction: 1.3339134674199054
  sensor_noise: 1.176919418443135
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.2983759816434226
    onset: 0.5
    duration: 1.6852061621838383
    rise: 0.7707591128642515
    off_axis_deg: 4.464600976651911
    tremor: 0.0679221231396631
  label: down
  faults: []
- name: sphere-down-2
  object:
    shape: sphere
    mass: 0.0602865199903829
    friction: 0.5633903026499741
  sensor_noise: 0.6794400143301292
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.6728500004260534
    onset: 0.5
    duration: 1.2419783152983803
    rise: 0.20470900384483054
    off_axis_deg: 8.261724454530366
    tremor: 0.007853499717667143
  label: down
  faults: []
- name: sphere-down-3
  object:
    shape: sphere
    mass: 0.0551848432068338
    friction: 0.6474358893351136
  sensor_noise: 0.5313480174883667
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.418905372580141
    onset: 0.5
    duration: 1.287020488922363
    rise: 0.3925965672491206
    off_axis_deg: 6.188092055372416
    tremor: 0.030119993228302482
  label: down
  faults: []
- name: sphere-down-4
  object:
    shape: sphere
    mass: 0.27441502188856765
    friction: 1.0813107786422402
  sensor_noise: 1.1678044613182175
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.018458106355874
    onset: 0.5
    duration: 1.3376368886157048
    rise: 0.4271209562458993
    off_axis_deg: 0.4853238672027005
    tremor: 0.04704061592793234
  label: down
  faults: []
- name: sphere-down-5
  object:
    shape: sphere
    mass: 0.2640123957976554
    friction: 0.7004081221067421
  sensor_noise: 0.711219821949977
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.436951985852189
    onset: 0.5
    duration: 1.773667637435218
    rise: 0.7370231781042904
    off_axis_deg: 13.177275751871873
    tremor: 0.05329620570205151
  label: down
  faults: []
- name: sphere-down-6
  object:
    shape: sphere
    mass: 0.13261193354013218
    friction: 0.8035168971503359
  sensor_noise: 1.3850229571966666
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.5755317450771043
    onset: 0.5
    duration: 1.3420443731707854
    rise: 0.4319681435627959
    off_axis_deg: 19.76326969011517
    tremor: 0.05942001420358119
  label: down
  faults: []
- name: sphere-down-7
  object:
    shape: sphere
    mass: 0.431522354252974
    friction: 0.9471464163668798
  sensor_noise: 0.6231183875338655
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.785357924774007
    onset: 0.5
    duration: 1.1244722859492682
    rise: 0.3036176158265957
    off_axis_deg: 16.647579589465174
    tremor: 0.002485516521269
  label: down
  faults: []
- name: sphere-down-8
  object:
    shape: sphere
    mass: 0.41642650972362577
    friction: 1.4026146005880182
  sensor_noise: 0.9953399142685294
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.110020645782159
    onset: 0.5
    duration: 1.6369036515029762
    rise: 0.755033159494995
    off_axis_deg: 0.46680625307450097
    tremor: 0.071747259571863
  label: down
  faults: []
- name: sphere-down-9
  object:
    shape: sphere
    mass: 0.34219889656534686
    friction: 1.472280901418825
  sensor_noise: 0.9970144304115865
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.562334021708354
    onset: 0.5
    duration: 1.4897641736323504
    rise: 0.6787446795469334
    off_axis_deg: 16.749159174270115
    tremor: 0.027908548825065643
  label: down
  faults: []
- name: sphere-down-10
  object:
    shape: sphere
    mass: 0.262979971271512
    friction: 1.0328970980789558
  sensor_noise: 1.5884939220076324
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.2689077181878483
    onset: 0.5
    duration: 1.7686414310063046
    rise: 0.379323667204911
    off_axis_deg: 13.055338768145077
    tremor: 0.028307242701878534
  label: down
  faults: []
- name: sphere-down-11
  object:
    shape: sphere
    mass: 0.07574306768611055
    friction: 1.4485724570455047
  sensor_noise: 1.9850394422160522
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3054657488934658
    onset: 0.5
    duration: 1.1797733600696831
    rise: 0.2712566024984954
    off_axis_deg: 16.459413695620835
    tremor: 0.06950445680588946
  label: down
  faults: []
- name: sphere-down-12
  object:
    shape: sphere
    mass: 0.19715397115165895
    friction: 1.115038025266975
  sensor_noise: 1.3074932254408118
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0117204282619898
    onset: 0.5
    duration: 2.115800759713242
    rise: 0.7753166955669293
    off_axis_deg: 8.412545817283032
    tremor: 0.010684109153029508
  label: down
  faults: []
- name: sphere-down-13
  object:
    shape: sphere
    mass: 0.07238895229930185
    friction: 1.4709408400387183
  sensor_noise: 1.6965408210802553
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.933113381300571
    onset: 0.5
    duration: 2.1741576926831807
    rise: 0.7110100983246306
    off_axis_deg: 15.353018430160098
    tremor: 0.07807599399561328
  label: down
  faults: []
- name: sphere-down-14
  object:
    shape: sphere
    mass: 0.17610796350137053
    friction: 1.304444060474784
  sensor_noise: 1.8598183067349947
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.071538114281841
    onset: 0.5
    duration: 1.6640521631612395
    rise: 0.3384379118923795
    off_axis_deg: 14.086329535203653
    tremor: 0.060519699814757646
  label: down
  faults: []
- name: sphere-down-15
  object:
    shape: sphere
    mass: 0.30408707192378454
    friction: 1.268834871330223
  sensor_noise: 0.8304543797373996
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.140990870921051
    onset: 0.5
    duration: 1.5547921375687406
    rise: 0.6331945883732097
    off_axis_deg: 19.53544678780734
    tremor: 0.07420764463967064
  label: down
  faults: []
- name: sphere-joint_grasp-0
  object:
    shape: sphere
    mass: 0.3723576139445646
    friction: 0.8971582166293278
  sensor_noise: 1.5902028037634164
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.25235110725858356
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09046393749281402
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-1
  object:
    shape: sphere
    mass: 0.2422609424520626
    friction: 1.084514878579812
  sensor_noise: 1.6259033429213143
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3043271804489861
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0780934340801427
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-2
  object:
    shape: sphere
    mass: 0.30540212897024904
    friction: 1.0843537032858004
  sensor_noise: 1.3752941780050145
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2693622161864657
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05559382583203229
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-3
  object:
    shape: sphere
    mass: 0.12358079905700939
    friction: 0.9057460692056362
  sensor_noise: 0.5924083761093626
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.27436637309840456
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.059960504148908925
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-4
  object:
    shape: sphere
    mass: 0.06018282961641363
    friction: 0.942242696940236
  sensor_noise: 1.6160615123355921
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28181596574416956
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09225247746208971
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-5
  object:
    shape: sphere
    mass: 0.31915397267243795
    friction: 1.2489583726801103
  sensor_noise: 1.7205301553829917
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2877481741238431
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.048777059308320665
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-6
  object:
    shape: sphere
    mass: 0.2729958326489226
    friction: 1.178450352524707
  sensor_noise: 0.8013678800181462
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.33337191609162575
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09438838223408824
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-7
  object:
    shape: sphere
    mass: 0.18444622597828814
    friction: 0.8421859321604102
  sensor_noise: 1.5731132214425276
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1474442610212933
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06158189382691326
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-8
  object:
    shape: sphere
    mass: 0.44033844809327793
    friction: 0.7189447210267825
  sensor_noise: 1.4031644197152424
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2078960444419573
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.043458131419178196
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-9
  object:
    shape: sphere
    mass: 0.18511072157229558
    friction: 1.3195212908262284
  sensor_noise: 0.53414159348029
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4464269898897937
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05644395706033224
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-10
  object:
    shape: sphere
    mass: 0.38315922682340914
    friction: 1.1112366669081482
  sensor_noise: 1.193490582961519
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4260781260642458
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06850122749418625
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-11
  object:
    shape: sphere
    mass: 0.40276034549250733
    friction: 0.6202270405179324
  sensor_noise: 0.8638909858325006
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3669333041430539
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02911174542966198
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-12
  object:
    shape: sphere
    mass: 0.25493349144729
    friction: 0.8128109011060116
  sensor_noise: 1.7428429342545622
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4569453295921889
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09057012841704168
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-13
  object:
    shape: sphere
    mass: 0.44616303815168806
    friction: 1.0715864970242297
  sensor_noise: 1.5734075026807726
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.33293396031141265
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08221157896184865
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-14
  object:
    shape: sphere
    mass: 0.05554497508106015
    friction: 1.484094599329555
  sensor_noise: 1.2739890479232865
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3261947912500527
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06936917875258013
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-15
  object:
    shape: sphere
    mass: 0.3942776150200012
    friction: 1.2883178687462582
  sensor_noise: 1.1035991760559436
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.35150502098550207
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09504363221124572
  label: joint_grasp
  faults: []
- name: sphere-twist-0
  object:
    shape: sphere
    mass: 0.36942306702283206
    friction: 1.1873063762670628
  sensor_noise: 1.8055665775860918
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.01607120622367099
    onset: 0.5
    duration: 1.1201840164139374
    rise: 0.28869036411262183
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-1
  object:
    shape: sphere
    mass: 0.08531233450799618
    friction: 1.143271450940882
  sensor_noise: 0.6627403702049253
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.015022086269268396
    onset: 0.5
    duration: 1.6236361391325258
    rise: 0.4363429758767685
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-2
  object:
    shape: sphere
    mass: 0.2538449598185053
    friction: 0.9347450328339293
  sensor_noise: 1.9716780125335498
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.038958077000255255
    onset: 0.5
    duration: 1.4288159291225
    rise: 0.4876875177480793
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-3
  object:
    shape: sphere
    mass: 0.33476559296678454
    friction: 1.2819003287929234
  sensor_noise: 1.9670086084055316
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.035791202216598136
    onset: 0.5
    duration: 1.234289306596431
    rise: 0.5280165068231479
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-4
  object:
    shape: sphere
    mass: 0.4144142754576436
    friction: 0.632603586265443
  sensor_noise: 0.8084212771320756
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.025333621417832408
    onset: 0.5
    duration: 0.8594708137959687
    rise: 0.2202022677768043
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-5
  object:
    shape: sphere
    mass: 0.3763682100370437
    friction: 0.5702220664263139
  sensor_noise: 0.9343674908467825
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.01571805163843888
    onset: 0.5
    duration: 1.4134489365153164
    rise: 0.3728079477441979
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-6
  object:
    shape: sphere
    mass: 0.18573007972122912
    friction: 1.290660603459325
  sensor_noise: 0.8264938032772466
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.037819667482299237
    onset: 0.5
    duration: 1.2354656744271184
    rise: 0.31720884775706276
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-7
  object:
    shape: sphere
    mass: 0.46234562406950197
    friction: 0.7210208811877764
  sensor_noise: 1.4332891101625618
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.010411486463416816
    onset: 0.5
    duration: 1.2046370523846561
    rise: 0.40213373056644075
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-8
  object:
    shape: sphere
    mass: 0.1939495516435228
    friction: 1.1140210217138946
  sensor_noise: 1.3363689974271555
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03479823176802194
    onset: 0.5
    duration: 1.0706102693116804
    rise: 0.25936629366589525
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-9
  object:
    shape: sphere
    mass: 0.06276884605385928
    friction: 0.5361070500426386
  sensor_noise: 1.6565187494656892
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.011223047776666346
    onset: 0.5
    duration: 1.0881142528694854
    rise: 0.3123718662190113
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-10
  object:
    shape: sphere
    mass: 0.15128325223639438
    friction: 1.2233476614931242
  sensor_noise: 0.7719834310509204
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.02503193474463536
    onset: 0.5
    duration: 1.5872241143059613
    rise: 0.5781013419254848
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-11
  object:
    shape: sphere
    mass: 0.3039350457697283
    friction: 1.3134092136632332
  sensor_noise: 1.3549440670479127
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.016254981775548523
    onset: 0.5
    duration: 1.1759664440242088
    rise: 0.3742349801823486
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-12
  object:
    shape: sphere
    mass: 0.09245176999326168
    friction: 1.3903425753659784
  sensor_noise: 0.58654813321716
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.016168658030327805
    onset: 0.5
    duration: 1.1035806902296013
    rise: 0.29454816058816774
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-13
  object:
    shape: sphere
    mass: 0.2835729637018248
    friction: 1.3898674074378092
  sensor_noise: 1.2510616769593368
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.01239178091372367
    onset: 0.5
    duration: 1.6074203044736406
    rise: 0.4463011264197758
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-14
  object:
    shape: sphere
    mass: 0.1800950212509076
    friction: 0.8869140479841318
  sensor_noise: 1.1948446864462345
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03544916012284819
    onset: 0.5
    duration: 1.6708117837050345
    rise: 0.4883538277127107
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-15
  object:
    shape: sphere
    mass: 0.41130407322239504
    friction: 0.9312275659172504
  sensor_noise: 1.1209288842526515
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.012964787854619707
    onset: 0.5
    duration: 1.2849722949046831
    rise: 0.31840062105434963
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-bump-0
  object:
    shape: sphere
    mass: 0.38595064015884845
    friction: 1.1563615773893763
  sensor_noise: 1.6230904176953143
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 4.9127334835938585
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-1
  object:
    shape: sphere
    mass: 0.29533017308529885
    friction: 0.8032132346464218
  sensor_noise: 0.8894940917364744
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.955388068291134
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-2
  object:
    shape: sphere
    mass: 0.2917160401962518
    friction: 0.5060838641555455
  sensor_noise: 1.542924778953699
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 3.4884341240438808
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-3
  object:
    shape: sphere
    mass: 0.2662084040041358
    friction: 0.5269342502236436
  sensor_noise: 1.3330805969308381
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.732372748054351
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-4
  object:
    shape: sphere
    mass: 0.3622036791896393
    friction: 0.6123858439865209
  sensor_noise: 1.8484958285864936
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.060483741219748
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-5
  object:
    shape: sphere
    mass: 0.10707969333828876
    friction: 0.5870993790491306
  sensor_noise: 1.1141794512782957
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.028669228631088
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-6
  object:
    shape: sphere
    mass: 0.2626606604426216
    friction: 0.8029261071655815
  sensor_noise: 1.939671365404969
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 3.074321579888856
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-7
  object:
    shape: sphere
    mass: 0.16109686438938062
    friction: 1.3883039525464793
  sensor_noise: 0.6719385469496603
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.917298137752866
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-8
  object:
    shape: sphere
    mass: 0.2173044925706541
    friction: 1.2686888629782769
  sensor_noise: 0.8253420286482355
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.151440804245217
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-9
  object:
    shape: sphere
    mass: 0.1309272389247785
    friction: 1.4975927253375287
  sensor_noise: 1.2910934093376547
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.100115662580416
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-10
  object:
    shape: sphere
    mass: 0.14572677270248802
    friction: 0.5871845553203228
  sensor_noise: 0.9904744235422009
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.184421990941461
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-11
  object:
    shape: sphere
    mass: 0.13633430799439672
    friction: 1.4776756498012715
  sensor_noise: 1.06511346189214
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 7.49883156308363
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-12
  object:
    shape: sphere
    mass: 0.3355291929599336
    friction: 0.5101042471749525
  sensor_noise: 1.732160175807669
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.997949472015645
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-13
  object:
    shape: sphere
    mass: 0.33848446072829746
    friction: 0.9674010132825083
  sensor_noise: 1.2634564170835936
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.013671161301735
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-14
  object:
    shape: sphere
    mass: 0.49376295215600147
    friction: 0.7234804661143428
  sensor_noise: 1.833193213110142
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 5.710760097547423
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-15
  object:
    shape: sphere
    mass: 0.3505251838784745
    friction: 0.893340734642384
  sensor_noise: 1.6817897838930165
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.384134154599809
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-insist-0
  object:
    shape: sphere
    mass: 0.22917193165621036
    friction: 0.7453127418179669
  sensor_noise: 1.9171324389999351
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.061049330890022
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.77164255887765
    tremor: 0.054049525260604504
    rate: 3.6240301937893316
  label: back
  faults: []
- name: sphere-insist-1
  object:
    shape: sphere
    mass: 0.22070938309898214
    friction: 0.8635076938271373
  sensor_noise: 0.6643033924890006
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.084899875551642
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.8290442519467001
    tremor: 0.036454647105274136
    rate: 6.204727067659232
  label: back
  faults: []
- name: sphere-insist-2
  object:
    shape: sphere
    mass: 0.23161992095576456
    friction: 1.121833356720213
  sensor_noise: 1.288885626970029
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.965087062482686
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.217895438267378
    tremor: 0.06758084628535464
    rate: 3.830227117163844
  label: back
  faults: []
- name: sphere-insist-3
  object:
    shape: sphere
    mass: 0.09767999434859642
    friction: 1.0691771895644326
  sensor_noise: 0.8542602895207012
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.664741583343812
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.235501510401937
    tremor: 0.022777342917274276
    rate: 4.531594753246032
  label: back
  faults: []
- name: sphere-insist-4
  object:
    shape: sphere
    mass: 0.0551131322790387
    friction: 1.259302098593013
  sensor_noise: 1.1772368482436073
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.021759976003189
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.227262344205673
    tremor: 0.05489161597163217
    rate: 3.7414827384967335
  label: back
  faults: []
- name: sphere-insist-5
  object:
    shape: sphere
    mass: 0.37948882692061225
    friction: 1.2407006778550453
  sensor_noise: 0.5281202028966256
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.192317067838438
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.4334429687396035
    tremor: 6.608607708326275e-05
    rate: 5.899353628415849
  label: back
  faults: []
- name: sphere-insist-6
  object:
    shape: sphere
    mass: 0.30583983422349437
    friction: 0.5697634018145613
  sensor_noise: 0.7541589523507628
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.7642826334955775
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.958257781912256
    tremor: 0.049850274918425405
    rate: 9.149560185314188
  label: back
  faults: []
- name: sphere-insist-7
  object:
    shape: sphere
    mass: 0.3667344064206668
    friction: 0.931940651462044
  sensor_noise: 1.9339251381207985
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.77482879905814
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.821849030796995
    tremor: 0.011021345991622277
    rate: 7.32558697334965
  label: back
  faults: []
- name: sphere-insist-8
  object:
    shape: sphere
    mass: 0.23734597724903206
    friction: 0.5171143186514237
  sensor_noise: 1.8535090614975607
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.035912884578667
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.603215920356895
    tremor: 0.05289995817159939
    rate: 4.957885931197448
  label: back
  faults: []
- name: sphere-insist-9
  object:
    shape: sphere
    mass: 0.40646537928428783
    friction: 1.0293313027700894
  sensor_noise: 1.6013602099899646
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.485305107413986
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.2420062163134675
    tremor: 0.037482155689853296
    rate: 4.42746934112404
  label: back
  faults: []
- name: sphere-insist-10
  object:
    shape: sphere
    mass: 0.34009729769159236
    friction: 1.2574133691235831
  sensor_noise: 0.6021897476972704
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.304760830685643
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.963327249098391
    tremor: 0.031515512707546586
    rate: 5.438418897755052
  label: back
  faults: []
- name: sphere-insist-11
  object:
    shape: sphere
    mass: 0.12892759986015934
    friction: 1.4964582983727042
  sensor_noise: 0.7773244525353886
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.759355114764336
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.812049419212399
    tremor: 0.007048567302783981
    rate: 8.084712709717378
  label: back
  faults: []
- name: sphere-insist-12
  object:
    shape: sphere
    mass: 0.43809201420886407
    friction: 1.084928462019188
  sensor_noise: 1.1620565696382883
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.816911277953654
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.886515584123213
    tremor: 0.06574623734831722
    rate: 2.2674048689277466
  label: back
  faults: []
- name: sphere-insist-13
  object:
    shape: sphere
    mass: 0.4749450102228865
    friction: 0.5732341094393417
  sensor_noise: 0.8942327003260031
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.866695770536391
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.025474101947443
    tremor: 0.04121589149101501
    rate: 7.483035564652761
  label: back
  faults: []
- name: sphere-insist-14
  object:
    shape: sphere
    mass: 0.49584678972048873
    friction: 1.4666014397950415
  sensor_noise: 1.1182149574206002
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.749817643627141
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.070558990573097
    tremor: 0.03898106236476328
    rate: 2.75977694144206
  label: back
  faults: []
- name: sphere-insist-15
  object:
    shape: sphere
    mass: 0.3848134845253639
    friction: 1.4020611815803465
  sensor_noise: 1.5639189762553114
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.530327757865101
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.51809738320446
    tremor: 0.03479863152602716
    rate: 3.782477461094259
  label: back
  faults: []
- name: sphere-approach-0
  object:
    shape: sphere
    mass: 0.2126207659613661
    friction: 0.7454782938009534
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2537726727331242
    displacement:
    - 0.05690434314768959
    - -0.4502169850906917
    - -0.260552532263524
    turn_deg:
    - 12.79530198548027
    - 26.382439825988126
    - 70.64033825459913
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.105220475205929
    onset: 2.6228972719587818
    duration: 1.6138051596962049
    rise: 0.5615052874652663
    off_axis_deg: 3.7503695274909132
    tremor: 0.00028123199176186556
  label: approach
  faults: []
- name: sphere-approach-1
  object:
    shape: sphere
    mass: 0.4496636889991888
    friction: 1.4098439130526756
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9921012442000302
    displacement:
    - -0.07992334791343805
    - -0.5383885322697051
    - 0.06198597059888485
    turn_deg:
    - 20.735399270590168
    - -18.972431987057767
    - -3.5732921669721236
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.305692519731698
    onset: 1.547204247162645
    duration: 1.5062573213828179
    rise: 0.5717972109592593
    off_axis_deg: 11.070214863291907
    tremor: 0.012947958219764867
  label: approach
  faults: []
- name: sphere-approach-2
  object:
    shape: sphere
    mass: 0.10342822528386023
    friction: 1.4435105295506365
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6618301689599773
    displacement:
    - -0.10800619886817947
    - 0.18698286352697413
    - 0.029415985054155193
    turn_deg:
    - 0.14391772832250813
    - -0.15020931742965812
    - 21.46596280998773
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.366460595844082
    duration: 1.3244600434465745
    rise: 0.29444067824738546
    off_axis_deg: 1.6278247204175234
    tremor: 0.05697684327902779
  label: approach
  faults: []
- name: sphere-approach-3
  object:
    shape: sphere
    mass: 0.2360905964672913
    friction: 1.0333844623021868
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9238502021456317
    displacement:
    - 0.06055074830675491
    - -0.17526485684806645
    - 0.2839120039229073
    turn_deg:
    - -24.14239534750111
    - -0.8108410282951092
    - -62.5059372140158
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7042808219882226
    onset: 2.1850453177506592
    duration: 1.4016957562130163
    rise: 0.5712976708903752
    off_axis_deg: 17.17488766263816
    tremor: 0.019530905720871718
  label: approach
  faults: []
- name: sphere-approach-4
  object:
    shape: sphere
    mass: 0.1636200478932024
    friction: 0.6480288699173962
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.072291753288617
    displacement:
    - -0.1100822127531212
    - -0.24607962195668653
    - 0.372299564955197
    turn_deg:
    - -6.664999172046419
    - -4.682192438333859
    - 30.654125830088887
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.255969946181672
    onset: 1.7561048879757135
    duration: 1.831627616373129
    rise: 0.429322420943716
    off_axis_deg: 14.112902038749473
    tremor: 0.07690371879487348
  label: approach
  faults: []
- name: sphere-approach-5
  object:
    shape: sphere
    mass: 0.4700172858766018
    friction: 1.276953479555821
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.939572622294107
    displacement:
    - 0.09407367051385505
    - -0.2119145740112437
    - -0.446229736859744
    turn_deg:
    - 5.326534966136237
    - -10.387882619743698
    - -5.327625579657848
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.362000993303867
    onset: 1.4464310171888837
    duration: 1.536332191837089
    rise: 0.30211733589552575
    off_axis_deg: 9.30896953995299
    tremor: 0.020843463169313833
  label: approach
  faults: []
- name: sphere-approach-6
  object:
    shape: sphere
    mass: 0.07450754754359205
    friction: 0.6043986747300458
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2695983361178935
    displacement:
    - -0.3679090184441893
    - -0.1175895106623583
    - 0.32347198972215097
    turn_deg:
    - -8.3658751408189
    - 4.630002051066805
    - 8.9701543606853
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0644531130349777
    onset: 1.8654705427889984
    duration: 1.2286167368708858
    rise: 0.37371127764022327
    off_axis_deg: 14.99800857603946
    tremor: 0.07017112374048973
  label: approach
  faults: []
- name: sphere-approach-7
  object:
    shape: sphere
    mass: 0.4537853492127507
    friction: 1.2157473575862738
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.96207189723117
    displacement:
    - -0.22626854992721718
    - 0.28829142922047524
    - -0.4190446161101513
    turn_deg:
    - 2.94045964438352
    - 21.68863125628954
    - 87.92479698559956
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.083003018135392
    onset: 2.175509670633904
    duration: 2.228866031614036
    rise: 0.7372478450294595
    off_axis_deg: 11.208906195344717
    tremor: 0.07208719287633372
  label: approach
  faults: []
- name: sphere-approach-8
  object:
    shape: sphere
    mass: 0.16574991065184094
    friction: 0.6322359413054086
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1881547821697098
    displacement:
    - -0.37078371048063485
    - -0.07921804785056562
    - -0.3936318703571083
    turn_deg:
    - 17.206629444760534
    - 11.621932004005282
    - -84.08181453744582
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2998426340413602
    onset: 2.3943397791725993
    duration: 1.5188250318798595
    rise: 0.5501410648624412
    off_axis_deg: 15.282626964814966
    tremor: 0.03631959357433287
  label: approach
  faults: []
- name: sphere-approach-9
  object:
    shape: sphere
    mass: 0.19094133078752334
    friction: 0.9177458557573598
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9011997491896899
    displacement:
    - -0.034471307249661416
    - -0.22809942432534783
    - -0.44724320283017094
    turn_deg:
    - 0.48015528687597414
    - -19.585160731493808
    - 52.43368208071581
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.427317395017021
    onset: 2.2171886967791115
    duration: 1.8487999422086945
    rise: 0.7385001016748756
    off_axis_deg: 19.89539920743639
    tremor: 0.03404268414099167
  label: approach
  faults: []
- name: sphere-approach-10
  object:
    shape: sphere
    mass: 0.14196998764881097
    friction: 1.155929602832662
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8085683456927061
    displacement:
    - -0.055582416890997854
    - 0.10497377808022297
    - -0.17065720054664316
    turn_deg:
    - 9.688216091467549
    - 4.864436367188177
    - 33.52143142847365
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.086760565847942
    onset: 1.5782189459042182
    duration: 1.7022533997926492
    rise: 0.4492139449814955
    off_axis_deg: 3.8939743539177174
    tremor: 0.04058846012255754
  label: approach
  faults: []
- name: sphere-approach-11
  object:
    shape: sphere
    mass: 0.2526527689949049
    friction: 1.453626971666504
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8380332480451649
    displacement:
    - -0.435503396175272
    - 0.15354752535468827
    - 0.031099301754120786
    turn_deg:
    - 13.11668166182138
    - 13.561280325136604
    - -82.70592420386782
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.483623135107048
    onset: 2.0685671710487803
    duration: 1.217256955297751
    rise: 0.3500114933504347
    off_axis_deg: 10.472397944661381
    tremor: 0.03535763808196604
  label: approach
  faults: []
- name: sphere-approach-12
  object:
    shape: sphere
    mass: 0.2539245574966271
    friction: 1.0557310049087854
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8986329751364438
    displacement:
    - -0.11651957107869013
    - 0.33817706385039237
    - 0.011730897438981251
    turn_deg:
    - 14.014281089008044
    - -10.76188272211199
    - 33.093400707970076
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.145749067927828
    onset: 1.6912784412248452
    duration: 1.7402851012795226
    rise: 0.5487723679624208
    off_axis_deg: 7.673596735183312
    tremor: 0.05688162881698846
  label: approach
  faults: []
- name: sphere-approach-13
  object:
    shape: sphere
    mass: 0.18344395614409403
    friction: 0.8802202580413716
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7049647704079671
    displacement:
    - 0.047495738416473296
    - 0.135001971067754
    - 0.1580033380762271
    turn_deg:
    - -8.237275698914653
    - 7.213829203361704
    - -9.673227312425368
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.354207765743756
    onset: 1.5555826601952036
    duration: 1.6866006050015487
    rise: 0.6429665565739323
    off_axis_deg: 13.565346846652664
    tremor: 0.06222358376393457
  label: approach
  faults: []
- name: sphere-approach-14
  object:
    shape: sphere
    mass: 0.4759877997423594
    friction: 0.5749570280633497
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8497849530133104
    displacement:
    - -0.051194730213956756
    - 0.03968942230829482
    - 0.24597118093062917
    turn_deg:
    - -7.693005538903818
    - 8.684471810071011
    - 38.30323806511984
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.236218737024011
    onset: 1.5729015776499198
    duration: 1.233512735010999
    rise: 0.40653302271344977
    off_axis_deg: 5.142868709302539
    tremor: 0.019480408818181524
  label: approach
  faults: []
- name: sphere-approach-15
  object:
    shape: sphere
    mass: 0.4930379582026993
    friction: 1.0624431535985308
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9288732196192098
    displacement:
    - 0.30048712989450904
    - -0.09396817319672784
    - 0.08508249725219233
    turn_deg:
    - -11.979635562800478
    - 0.6751052701282271
    - -25.714985965545324
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9339213249502505
    onset: 2.3540128526567887
    duration: 1.8565724956224716
    rise: 0.3849612690515911
    off_axis_deg: 3.6861985520146234
    tremor: 0.058613613173729213
  label: approach
  faults: []
- name: sphere-sequence-front-up
  object:
    shape: sphere
    mass: 0.46958623888728424
    friction: 1.474881108227125
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7238718270796953
    onset: 0.5
    duration: 1.5864794893094722
    rise: 0.39350231304792616
    off_axis_deg: 19.30843082116173
    tremor: 0.04328037942038191
  - kind: pull
    direction: up
    magnitude: 4.971494197851445
    onset: 2.8864794893094725
    duration: 1.0885835322947486
    rise: 0.27931608209599407
    off_axis_deg: 8.124815615850025
    tremor: 0.04026234662925139
  - kind: pull
    direction: back
    magnitude: 3.202423155387264
    onset: 4.775063021604221
    duration: 1.4541246051632544
    rise: 0.327488798202015
    off_axis_deg: 11.109369580798042
    tremor: 0.0017802007543611254
  label: sequence
  faults: []
- name: sphere-sequence-front-down
  object:
    shape: sphere
    mass: 0.1853935719413518
    friction: 0.5422782171559417
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.0831683903705946
    onset: 0.5
    duration: 2.0920309634857563
    rise: 0.6325684908658695
    off_axis_deg: 10.473784184028558
    tremor: 0.012222303225495921
  - kind: pull
    direction: down
    magnitude: 4.715208811214001
    onset: 3.392030963485756
    duration: 1.17794474392812
    rise: 0.31609831965894014
    off_axis_deg: 19.39260663437948
    tremor: 0.043756934459453084
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.369975707413876
    duration: 1.5370534666521931
    rise: 0.5937885781251206
    off_axis_deg: 5.5134213265098
    tremor: 0.011816522571025364
  label: sequence
  faults: []
- name: sphere-sequence-front-twist
  object:
    shape: sphere
    mass: 0.44049380183284903
    friction: 1.205519190151632
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.9647415102874106
    onset: 0.5
    duration: 1.3431901883966146
    rise: 0.340250654193455
    off_axis_deg: 3.9108131957139958
    tremor: 0.022200966124993126
  - kind: torque
    axis: roll
    magnitude: 0.03992204341892226
    onset: 2.6431901883966145
    duration: 0.9002383366649767
    rise: 0.23453750824857625
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.902631515822219
    onset: 4.343428525061591
    duration: 1.812241735823453
    rise: 0.751330553409538
    off_axis_deg: 9.497524770113895
    tremor: 0.055750055374761846
  label: sequence
  faults: []
- name: sphere-sequence-front-bump
  object:
    shape: sphere
    mass: 0.47103545857790763
    friction: 1.300576545611736
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.868558346497009
    onset: 0.5
    duration: 1.7662621554823925
    rise: 0.36600690597080965
    off_axis_deg: 8.735482619894281
    tremor: 0.06351777660984013
  - kind: impulse
    direction: back
    magnitude: 9.734323165512059
    onset: 3.0662621554823923
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0134641645986284
    onset: 3.8862621554823926
    duration: 1.7796343781417892
    rise: 0.3716196740147919
    off_axis_deg: 17.611462545912147
    tremor: 0.03529771219736465
  label: sequence
  faults: []
- name: sphere-sequence-up-front
  object:
    shape: sphere
    mass: 0.1136088622820012
    friction: 0.7444704509664896
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.3875926093601896
    onset: 0.5
    duration: 1.1747593471480808
    rise: 0.20969481594653638
    off_axis_deg: 17.182323249502208
    tremor: 0.013636462422746343
  - kind: pull
    direction: front
    magnitude: 3.0345363819266518
    onset: 2.4747593471480807
    duration: 1.604148678936638
    rise: 0.74261007202748
    off_axis_deg: 8.352993524075668
    tremor: 0.051076916332761846
  - kind: pull
    direction: back
    magnitude: 4.519874201628057
    onset: 4.878908026084718
    duration: 1.817025479838627
    rise: 0.5555435311963495
    off_axis_deg: 19.029784188296752
    tremor: 0.0477515772221473
  label: sequence
  faults: []
- name: sphere-sequence-up-down
  object:
    shape: sphere
    mass: 0.4958158884390389
    friction: 1.4103859209663638
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.465271050632503
    onset: 0.5
    duration: 1.343661134484025
    rise: 0.4563452047866206
    off_axis_deg: 9.801903173086195
    tremor: 0.04639723448704357
  - kind: pull
    direction: down
    magnitude: 3.62238941851004
    onset: 2.643661134484025
    duration: 1.8034302429157665
    rise: 0.7123612984059473
    off_axis_deg: 17.56046206392862
    tremor: 0.027520884324576046
  - kind: pull
    direction: back
    magnitude: 2.6029237823261644
    onset: 5.247091377399792
    duration: 1.595755675197938
    rise: 0.22692963003673042
    off_axis_deg: 7.303743290376527
    tremor: 0.009555624579788553
  label: sequence
  faults: []
- name: sphere-sequence-up-twist
  object:
    shape: sphere
    mass: 0.17390733446581885
    friction: 1.0460974816200972
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.9421462703539007
    onset: 0.5
    duration: 1.8999078408770536
    rise: 0.7178549138832606
    off_axis_deg: 11.025505573673907
    tremor: 0.016141688172926508
  - kind: torque
    axis: -yaw
    magnitude: 0.02698780897813957
    onset: 3.199907840877054
    duration: 1.1929608504467195
    rise: 0.5475893527522067
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.666505920509646
    onset: 5.192868691323773
    duration: 1.808189519999538
    rise: 0.5167842585591584
    off_axis_deg: 4.920268733823326
    tremor: 0.03592349070255505
  label: sequence
  faults: []
- name: sphere-sequence-up-bump
  object:
    shape: sphere
    mass: 0.3914864355735295
    friction: 0.8632422401663373
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.4885154274648698
    onset: 0.5
    duration: 1.6644593993746604
    rise: 0.4345317549183174
    off_axis_deg: 10.206697812430829
    tremor: 0.048809961605496624
  - kind: impulse
    direction: down
    magnitude: 5.868648367186142
    onset: 2.96445939937466
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.325546246526368
    onset: 3.7844593993746605
    duration: 1.4285220908829195
    rise: 0.5230161810378713
    off_axis_deg: 14.756836199185468
    tremor: 0.07114515089292661
  label: sequence
  faults: []
- name: sphere-sequence-down-front
  object:
    shape: sphere
    mass: 0.4879459110576961
    friction: 1.0674014157047969
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.4286987971775456
    onset: 0.5
    duration: 2.255212040756871
    rise: 0.7969833519159197
    off_axis_deg: 15.383640969195651
    tremor: 0.024077349076342954
  - kind: pull
    direction: front
    magnitude: 1.441985195251076
    onset: 3.555212040756871
    duration: 1.2749448230054545
    rise: 0.42248969718558693
    off_axis_deg: 0.3563505503759057
    tremor: 0.057364980883844896
  - kind: pull
    direction: back
    magnitude: 3.8747046681853283
    onset: 5.630156863762325
    duration: 1.5147263682456296
    rise: 0.5638327624756854
    off_axis_deg: 0.19773525674792847
    tremor: 0.05542434043334426
  label: sequence
  faults: []
- name: sphere-sequence-down-up
  object:
    shape: sphere
    mass: 0.29679657417861127
    friction: 1.1330234917125552
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.6617041073254302
    onset: 0.5
    duration: 2.213545086657083
    rise: 0.7923168325582555
    off_axis_deg: 12.258056979544245
    tremor: 0.071667623764098
  - kind: pull
    direction: up
    magnitude: 4.618152111886395
    onset: 3.513545086657083
    duration: 2.1627869365374277
    rise: 0.7370337079548921
    off_axis_deg: 13.545536839823967
    tremor: 0.015260951287098692
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 6.4763320231945105
    duration: 1.6473267756483931
    rise: 0.2754718859779778
    off_axis_deg: 14.610893566102114
    tremor: 0.0650263182194604
  label: sequence
  faults: []
- name: sphere-sequence-down-twist
  object:
    shape: sphere
    mass: 0.20768321648940602
    friction: 0.7423067575738743
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.999119485577523
    onset: 0.5
    duration: 1.6933885141978762
    rise: 0.25483202556424
    off_axis_deg: 10.871788150967845
    tremor: 0.025208216934552354
  - kind: torque
    axis: -roll
    magnitude: 0.01833665998311345
    onset: 2.9933885141978758
    duration: 0.916713232396142
    rise: 0.2996993176317694
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.665842726049557
    onset: 4.710101746594018
    duration: 1.6265555667783587
    rise: 0.5038231351533756
    off_axis_deg: 0.9217330663516932
    tremor: 0.07331025390548856
  label: sequence
  faults: []
- name: sphere-sequence-down-bump
  object:
    shape: sphere
    mass: 0.3071378728227494
    friction: 0.7436371465166675
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.746204651654777
    onset: 0.5
    duration: 2.1015562037270845
    rise: 0.7250543294452798
    off_axis_deg: 16.731300743587692
    tremor: 0.07084325352693745
  - kind: impulse
    direction: right
    magnitude: 6.320895051071186
    onset: 3.4015562037270843
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.970305980339121
    onset: 4.221556203727085
    duration: 2.0026100210995246
    rise: 0.6656191809098155
    off_axis_deg: 10.500182851929566
    tremor: 0.01726793775753806
  label: sequence
  faults: []
- name: sphere-sequence-twist-front
  object:
    shape: sphere
    mass: 0.08751483835566376
    friction: 1.0026995314133864
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.011108411625281818
    onset: 0.5
    duration: 1.175780703538476
    rise: 0.3131285628778298
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.3413565777582503
    onset: 2.475780703538476
    duration: 1.7728352765590982
    rise: 0.578540543202537
    off_axis_deg: 2.5227195985779205
    tremor: 0.06198289108873474
  - kind: pull
    direction: back
    magnitude: 3.4379230005515558
    onset: 5.048615980097574
    duration: 1.9597737656210192
    rise: 0.6833474860320785
    off_axis_deg: 8.107121179246572
    tremor: 0.047152100395067266
  label: sequence
  faults: []
- name: sphere-sequence-twist-up
  object:
    shape: sphere
    mass: 0.14343519250701808
    friction: 1.334730681151661
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.035782718018466685
    onset: 0.5
    duration: 1.3037692590596464
    rise: 0.20927387078897006
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.7448973966227648
    onset: 2.6037692590596464
    duration: 1.491692914232861
    rise: 0.25381530477745373
    off_axis_deg: 12.831032412388039
    tremor: 0.03477677547188009
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.895462173292507
    duration: 1.6347832000001021
    rise: 0.7405883593353382
    off_axis_deg: 16.173971017153587
    tremor: 0.06450210954792737
  label: sequence
  faults: []
- name: sphere-sequence-twist-down
  object:
    shape: sphere
    mass: 0.4080654357749391
    friction: 1.474889378116147
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.022155114497773815
    onset: 0.5
    duration: 0.9836954819122458
    rise: 0.34548915206139186
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 4.8267298901545725
    onset: 2.283695481912246
    duration: 1.600442205965951
    rise: 0.27145023468283863
    off_axis_deg: 18.931512779341073
    tremor: 0.022676229662815663
  - kind: pull
    direction: back
    magnitude: 2.482961724699499
    onset: 4.684137687878197
    duration: 1.8371494824878376
    rise: 0.755215503282016
    off_axis_deg: 3.6585604803429517
    tremor: 0.010482507192841864
  label: sequence
  faults: []
- name: sphere-sequence-twist-bump
  object:
    shape: sphere
    mass: 0.3648366530423922
    friction: 1.101197937851649
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03248199303758395
    onset: 0.5
    duration: 0.933806203043213
    rise: 0.2576344027981239
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: left
    magnitude: 7.0322923664826975
    onset: 2.233806203043213
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.7929781327504055
    onset: 3.053806203043213
    duration: 1.407756951209788
    rise: 0.3240851771767092
    off_axis_deg: 12.291247285253416
    tremor: 0.020956456638389395
  label: sequence
  faults: []
- name: sphere-sequence-bump-front
  object:
    shape: sphere
    mass: 0.17167170998483128
    friction: 0.9696353575847895
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.3576118980980776
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.23177347898856
    onset: 1.32
    duration: 1.2483075287361203
    rise: 0.3492403957783832
    off_axis_deg: 8.045112053783644
    tremor: 0.06193914500344814
  - kind: pull
    direction: back
    magnitude: 2.5652777806720923
    onset: 3.3683075287361204
    duration: 1.8108187840353127
    rise: 0.7771033067807358
    off_axis_deg: 10.641952993606779
    tremor: 0.025543187998420817
  label: sequence
  faults: []
- name: sphere-sequence-bump-up
  object:
    shape: sphere
    mass: 0.4812796497644662
    friction: 0.8886084069233572
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.23376857427662
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.789242445026328
    onset: 1.32
    duration: 1.8584044212838768
    rise: 0.37146007199576125
    off_axis_deg: 5.745685770687377
    tremor: 0.013554551441898726
  - kind: pull
    direction: back
    magnitude: 4.039485794533401
    onset: 3.9784044212838765
    duration: 1.4893641866203873
    rise: 0.3763606177799521
    off_axis_deg: 6.6793918787607005
    tremor: 5.22577481463582e-05
  label: sequence
  faults: []
- name: sphere-sequence-bump-down
  object:
    shape: sphere
    mass: 0.26482129420615924
    friction: 1.4163903481961553
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.51535779517302
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.2344317824163378
    onset: 1.32
    duration: 1.4867856756837274
    rise: 0.4475884486945247
    off_axis_deg: 9.09570557363459
    tremor: 0.039895938443037696
  - kind: pull
    direction: back
    magnitude: 2.869437763061611
    onset: 3.606785675683727
    duration: 1.1757598984497521
    rise: 0.3646036413476761
    off_axis_deg: 8.250292597331699
    tremor: 0.04403513242279992
  label: sequence
  faults: []
- name: sphere-sequence-bump-twist
  object:
    shape: sphere
    mass: 0.18241153123069603
    friction: 0.5111962085933133
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 7.885837879155406
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: yaw
    magnitude: 0.035262921751656406
    onset: 1.32
    duration: 1.3001532079054028
    rise: 0.4940106068736398
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.2567151399217966
    onset: 3.420153207905403
    duration: 1.7137815228291555
    rise: 0.6397754416318245
    off_axis_deg: 6.854222832425608
    tremor: 0.012276502208777105
  label: sequence
  faults: []
