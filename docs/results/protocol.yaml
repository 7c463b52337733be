seed: 101
trials:
- name: cube-back-0
  object:
    shape: cube
    mass: 0.47458962752474926
    friction: 0.8594210333415732
  grasp_force: 2.170883247181986
  sensor_noise: 1.3869172778441177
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
    magnitude: 4.690902745691657
    onset: 0.5
    duration: 1.7851292179931555
    rise: 0.376597136718157
    off_axis_deg: 7.282768525810457
    tremor: 0.07785414517063152
  label: back
  faults: []
- name: cube-back-1
  object:
    shape: cube
    mass: 0.15103594883080906
    friction: 1.3054958679281221
  grasp_force: 2.1085377387685065
  sensor_noise: 1.20659078183855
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
    magnitude: 4.579192812331188
    onset: 0.5
    duration: 1.4200260490008783
    rise: 0.21848328233060582
    off_axis_deg: 7.806165153063547
    tremor: 0.02837432297719224
  label: back
  faults: []
- name: cube-back-2
  object:
    shape: cube
    mass: 0.3433878587571823
    friction: 0.8470284246126759
  grasp_force: 2.004547944889502
  sensor_noise: 1.0564035540654666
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
    magnitude: 2.0016368013188015
    onset: 0.5
    duration: 1.6217958391138236
    rise: 0.2331217123683261
    off_axis_deg: 16.36308829250685
    tremor: 0.05338603409886952
  label: back
  faults: []
- name: cube-back-3
  object:
    shape: cube
    mass: 0.26176441599413774
    friction: 1.4698444927156449
  grasp_force: 2.2041564523877604
  sensor_noise: 0.8676011918803336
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
    magnitude: 4.823804989068188
    onset: 0.5
    duration: 1.8904605488478905
    rise: 0.5405282536323222
    off_axis_deg: 7.387005594637803
    tremor: 0.037593893275307384
  label: back
  faults: []
- name: cube-back-4
  object:
    shape: cube
    mass: 0.283022072278182
    friction: 1.4018934016953992
  grasp_force: 2.1285773273684256
  sensor_noise: 1.0972068852701193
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
    magnitude: 1.3692392242842457
    onset: 0.5
    duration: 1.6216492802635303
    rise: 0.4772248098012586
    off_axis_deg: 4.5804472763319755
    tremor: 0.0074505622364233835
  label: back
  faults: []
- name: cube-back-5
  object:
    shape: cube
    mass: 0.09107456907412922
    friction: 0.7158254595271545
  grasp_force: 2.119475834584286
  sensor_noise: 0.768774837381281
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
    magnitude: 3.4104762347253263
    onset: 0.5
    duration: 2.0174180937359774
    rise: 0.5410322949825133
    off_axis_deg: 9.163996962517103
    tremor: 0.06196218489489669
  label: back
  faults: []
- name: cube-back-6
  object:
    shape: cube
    mass: 0.0657024442957967
    friction: 1.144606618681681
  grasp_force: 2.2881819975689606
  sensor_noise: 0.5710741923979085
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
    magnitude: 1.6231134592090295
    onset: 0.5
    duration: 2.0172639883447885
    rise: 0.7445898928108217
    off_axis_deg: 0.5055584249885725
    tremor: 0.004917247320119271
  label: back
  faults: []
- name: cube-back-7
  object:
    shape: cube
    mass: 0.11061349528498683
    friction: 1.4013229582659554
  grasp_force: 2.169733363227762
  sensor_noise: 1.4926825155577306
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
    magnitude: 2.1750437852267037
    onset: 0.5
    duration: 1.7593478062159977
    rise: 0.5896741052518331
    off_axis_deg: 9.637370696583234
    tremor: 0.07608918762797078
  label: back
  faults: []
- name: cube-back-8
  object:
    shape: cube
    mass: 0.25439184391776437
    friction: 1.2469234737285533
  grasp_force: 1.9151918566181545
  sensor_noise: 1.8881374263922228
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
    magnitude: 4.967542894134716
    onset: 0.5
    duration: 1.6703532325744286
    rise: 0.7114233925315852
    off_axis_deg: 17.407702586248387
    tremor: 0.03815922866269501
  label: back
  faults: []
- name: cube-back-9
  object:
    shape: cube
    mass: 0.27922195139036204
    friction: 1.0417980970465215
  grasp_force: 1.7551042499410106
  sensor_noise: 1.8216166463591215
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
    magnitude: 1.421226068672064
    onset: 0.5
    duration: 1.8799769830070183
    rise: 0.5626370193585994
    off_axis_deg: 2.2687016442490626
    tremor: 0.0304998604075002
  label: back
  faults: []
- name: cube-back-10
  object:
    shape: cube
    mass: 0.35128699081482123
    friction: 0.9652623429700509
  grasp_force: 1.738981737302973
  sensor_noise: 1.433392923996088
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
    magnitude: 2.5253557716036843
    onset: 0.5
    duration: 1.3341028592063973
    rise: 0.42003670011325056
    off_axis_deg: 3.6782459110005528
    tremor: 0.07944712038976058
  label: back
  faults: []
- name: cube-back-11
  object:
    shape: cube
    mass: 0.32200044812258066
    friction: 1.0874248353865559
  grasp_force: 2.1685855150147635
  sensor_noise: 1.075308267510922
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
    magnitude: 3.4286638102855465
    onset: 0.5
    duration: 1.3758804998689884
    rise: 0.29249611842077783
    off_axis_deg: 8.069117114956994
    tremor: 0.007026478742399434
  label: back
  faults: []
- name: cube-back-12
  object:
    shape: cube
    mass: 0.2394072947523873
    friction: 0.5519361161203101
  grasp_force: 2.2411741530357183
  sensor_noise: 1.0622748925165477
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
    magnitude: 3.3533194385433114
    onset: 0.5
    duration: 1.737291855580167
    rise: 0.6291907877147414
    off_axis_deg: 6.769025975564205
    tremor: 0.0025552752363765395
  label: back
  faults: []
- name: cube-back-13
  object:
    shape: cube
    mass: 0.34456699468068236
    friction: 0.599454578852773
  grasp_force: 1.8408812546973372
  sensor_noise: 1.9383621755387497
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
    magnitude: 2.449984726302756
    onset: 0.5
    duration: 1.7084261196386206
    rise: 0.42550281111828925
    off_axis_deg: 5.394947233302347
    tremor: 0.02945517835746694
  label: back
  faults: []
- name: cube-back-14
  object:
    shape: cube
    mass: 0.18836498073461083
    friction: 1.1953240533115017
  grasp_force: 1.74636990265733
  sensor_noise: 1.0713642977015454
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
    magnitude: 3.5638072321948697
    onset: 0.5
    duration: 1.9309630006613867
    rise: 0.7983578252046448
    off_axis_deg: 5.783912878663253
    tremor: 0.0018140884992314012
  label: back
  faults: []
- name: cube-back-15
  object:
    shape: cube
    mass: 0.45927217508945384
    friction: 1.420802793483949
  grasp_force: 2.287109375571032
  sensor_noise: 1.219217626311198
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
    magnitude: 2.155988809850101
    onset: 0.5
    duration: 1.9358535195038418
    rise: 0.5559750124001426
    off_axis_deg: 11.653092438887391
    tremor: 0.023733811109694757
  label: back
  faults: []
- name: cube-back-16
  object:
    shape: cube
    mass: 0.18277660989915284
    friction: 0.8562295302425523
  grasp_force: 2.1024172556338803
  sensor_noise: 1.6543549028808808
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
    magnitude: 4.7155428647713045
    onset: 0.5
    duration: 1.5894291498265305
    rise: 0.26223817409517497
    off_axis_deg: 16.097521675584936
    tremor: 0.015802814654631073
  label: back
  faults: []
- name: cube-back-17
  object:
    shape: cube
    mass: 0.11429324881095602
    friction: 1.2342128323586046
  grasp_force: 2.2633790381577836
  sensor_noise: 1.0200940488434562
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
    magnitude: 2.3061953153106822
    onset: 0.5
    duration: 1.646421700370026
    rise: 0.2599997135016419
    off_axis_deg: 16.475022687345096
    tremor: 0.018748382453899932
  label: back
  faults: []
- name: cube-back-18
  object:
    shape: cube
    mass: 0.11970285426732319
    friction: 0.9954866224987382
  grasp_force: 1.8923203031044216
  sensor_noise: 1.7759917723157568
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
    magnitude: 1.9070718335082564
    onset: 0.5
    duration: 1.580316071547569
    rise: 0.47898512889577255
    off_axis_deg: 4.4522644034403225
    tremor: 0.05631146662152747
  label: back
  faults: []
- name: cube-back-19
  object:
    shape: cube
    mass: 0.48741167504782773
    friction: 1.10844306701253
  grasp_force: 1.8425404525005935
  sensor_noise: 1.7180844717947878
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
    magnitude: 1.3526129879538957
    onset: 0.5
    duration: 1.326506160336265
    rise: 0.41890717991226
    off_axis_deg: 7.417628930696201
    tremor: 0.06678853396740393
  label: back
  faults: []
- name: cube-back-20
  object:
    shape: cube
    mass: 0.15199917264639662
    friction: 1.2824811859229739
  grasp_force: 1.7494177198427474
  sensor_noise: 1.7594472867780446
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
    magnitude: 1.353077786209378
    onset: 0.5
    duration: 1.4586568625121767
    rise: 0.6289921150430162
    off_axis_deg: 5.029342636586909
    tremor: 0.014338165605205129
  label: back
  faults: []
- name: cube-back-21
  object:
    shape: cube
    mass: 0.3413165138821383
    friction: 0.9710393320583972
  grasp_force: 2.0438353172261947
  sensor_noise: 0.9277774942564105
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
    magnitude: 1.4084982280210991
    onset: 0.5
    duration: 2.0510773168272403
    rise: 0.7870205862683228
    off_axis_deg: 10.630344399443896
    tremor: 0.07919000261355608
  label: back
  faults: []
- name: cube-back-22
  object:
    shape: cube
    mass: 0.4796850758847629
    friction: 0.979624972698697
  grasp_force: 1.9688045856081415
  sensor_noise: 1.0349959014226855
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
    magnitude: 3.7273725028750375
    onset: 0.5
    duration: 1.7238994345728935
    rise: 0.3031078627821649
    off_axis_deg: 9.523956057542442
    tremor: 0.0734084430759256
  label: back
  faults: []
- name: cube-back-23
  object:
    shape: cube
    mass: 0.16031609981392406
    friction: 0.7670815140492316
  grasp_force: 2.273083481036185
  sensor_noise: 1.8791690719347858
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
    magnitude: 3.2031344928329917
    onset: 0.5
    duration: 1.5546763494663287
    rise: 0.5074306410087399
    off_axis_deg: 0.570330195942621
    tremor: 0.029986287844609424
  label: back
  faults: []
- name: cube-front-0
  object:
    shape: cube
    mass: 0.4932909080520032
    friction: 1.0081698139337787
  grasp_force: 2.1843054164471885
  sensor_noise: 0.7413410649632249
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
    magnitude: 3.361174286167042
    onset: 0.5
    duration: 2.131163340969789
    rise: 0.6404980488721239
    off_axis_deg: 6.237081173928239
    tremor: 0.037321814538397675
  label: front
  faults: []
- name: cube-front-1
  object:
    shape: cube
    mass: 0.1722088123799234
    friction: 1.2373789941158027
  grasp_force: 1.7411196172802528
  sensor_noise: 1.5969715866767014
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
    magnitude: 1.9925066002492011
    onset: 0.5
    duration: 1.7516557865240059
    rise: 0.7006492712959469
    off_axis_deg: 6.910130959035703
    tremor: 0.07011406365356049
  label: front
  faults: []
- name: cube-front-2
  object:
    shape: cube
    mass: 0.120138763134194
    friction: 1.4143115660257737
  grasp_force: 1.7555598216389237
  sensor_noise: 0.5556206718785099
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
    magnitude: 1.2614190035815822
    onset: 0.5
    duration: 1.8847880902007206
    rise: 0.6870749594113672
    off_axis_deg: 10.356850494509043
    tremor: 0.07086440637890844
  label: front
  faults: []
- name: cube-front-3
  object:
    shape: cube
    mass: 0.35346193209996446
    friction: 1.4821016257120705
  grasp_force: 2.108920022630494
  sensor_noise: 1.0014298772043553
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
    magnitude: 1.3163335022372995
    onset: 0.5
    duration: 2.039998970225129
    rise: 0.7624523404137069
    off_axis_deg: 2.164587238452078
    tremor: 0.014342386612291485
  label: front
  faults: []
- name: cube-front-4
  object:
    shape: cube
    mass: 0.2238429206076954
    friction: 0.999680016091308
  grasp_force: 1.7321494918473967
  sensor_noise: 1.108550466906121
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
    magnitude: 2.115701517993888
    onset: 0.5
    duration: 1.6064617798177285
    rise: 0.5221966477653206
    off_axis_deg: 15.590550340537224
    tremor: 0.015237868978632437
  label: front
  faults: []
- name: cube-front-5
  object:
    shape: cube
    mass: 0.1890512825024357
    friction: 0.77609142123721
  grasp_force: 1.8493619256612204
  sensor_noise: 0.5559083918800118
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
    magnitude: 3.0344429627874567
    onset: 0.5
    duration: 1.80294177299141
    rise: 0.7740460644042304
    off_axis_deg: 17.609577076952473
    tremor: 0.0017545486657871835
  label: front
  faults: []
- name: cube-front-6
  object:
    shape: cube
    mass: 0.09769452545976545
    friction: 0.5187787312997335
  grasp_force: 1.718353667258128
  sensor_noise: 0.5039629994150426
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
    magnitude: 3.870256286307897
    onset: 0.5
    duration: 1.6130052239964625
    rise: 0.5651298091384298
    off_axis_deg: 18.560028818306225
    tremor: 0.060452625937095064
  label: front
  faults: []
- name: cube-front-7
  object:
    shape: cube
    mass: 0.49456751264785936
    friction: 1.2682878869392342
  grasp_force: 2.01346550256068
  sensor_noise: 0.5841361180211226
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
    magnitude: 2.307177753817358
    onset: 0.5
    duration: 1.1670194958325142
    rise: 0.2718411703212889
    off_axis_deg: 12.748948710717736
    tremor: 0.005560195535652293
  label: front
  faults: []
- name: cube-front-8
  object:
    shape: cube
    mass: 0.2940991355505312
    friction: 0.8632457598663504
  grasp_force: 1.9303366135813196
  sensor_noise: 0.6185583235078782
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
    magnitude: 4.056084936178156
    onset: 0.5
    duration: 1.6547424225921135
    rise: 0.6314070506432777
    off_axis_deg: 7.527303598696793
    tremor: 0.05539280634157767
  label: front
  faults: []
- name: cube-front-9
  object:
    shape: cube
    mass: 0.1093578858547912
    friction: 1.114569279901553
  grasp_force: 1.9052621664967122
  sensor_noise: 1.550669586734625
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
    magnitude: 2.2471688198674693
    onset: 0.5
    duration: 1.5772822477159592
    rise: 0.5813023560449153
    off_axis_deg: 7.8380057317528
    tremor: 0.02367633451806669
  label: front
  faults: []
- name: cube-front-10
  object:
    shape: cube
    mass: 0.39152943602100887
    friction: 1.2905969472242202
  grasp_force: 1.997291313144439
  sensor_noise: 0.8553936314154191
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
    magnitude: 4.02583837450929
    onset: 0.5
    duration: 1.6773414009332166
    rise: 0.4954627260572019
    off_axis_deg: 0.3105159172533445
    tremor: 0.0070087455816729705
  label: front
  faults: []
- name: cube-front-11
  object:
    shape: cube
    mass: 0.2230127324484386
    friction: 1.3426312876611304
  grasp_force: 1.9565731392751256
  sensor_noise: 1.4353164047240279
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
    magnitude: 1.3236093053845277
    onset: 0.5
    duration: 1.6729241828142434
    rise: 0.5386223230719164
    off_axis_deg: 8.632778963761051
    tremor: 0.03663703488649813
  label: front
  faults: []
- name: cube-front-12
  object:
    shape: cube
    mass: 0.45982544983184476
    friction: 0.79934480160508
  grasp_force: 2.2864728936985514
  sensor_noise: 1.2080379669869288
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
    magnitude: 3.849402641738734
    onset: 0.5
    duration: 1.620599254341292
    rise: 0.4866287650905656
    off_axis_deg: 1.1834087052135445
    tremor: 0.044974363889783195
  label: front
  faults: []
- name: cube-front-13
  object:
    shape: cube
    mass: 0.08900641826129899
    friction: 1.4293267001580552
  grasp_force: 1.8868039696301528
  sensor_noise: 1.900598372276285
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
    magnitude: 4.125249941214122
    onset: 0.5
    duration: 1.6656419977853738
    rise: 0.5111583524744283
    off_axis_deg: 4.213310364921434
    tremor: 0.07976597460532188
  label: front
  faults: []
- name: cube-front-14
  object:
    shape: cube
    mass: 0.33546987140888773
    friction: 0.9505774508739673
  grasp_force: 2.264148569703234
  sensor_noise: 1.3346766192321127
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
    magnitude: 1.7946206192985783
    onset: 0.5
    duration: 1.4773547760574486
    rise: 0.4437587125001752
    off_axis_deg: 16.23186580206788
    tremor: 0.012922529955699735
  label: front
  faults: []
- name: cube-front-15
  object:
    shape: cube
    mass: 0.2582987324921195
    friction: 1.1427808242323545
  grasp_force: 1.9664957821357696
  sensor_noise: 1.0984126837651267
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
    magnitude: 4.262873990345771
    onset: 0.5
    duration: 1.0739829106366552
    rise: 0.2222159288655536
    off_axis_deg: 8.654910907754909
    tremor: 0.006743937357183327
  label: front
  faults: []
- name: cube-front-16
  object:
    shape: cube
    mass: 0.19133341681089172
    friction: 1.2808576459926289
  grasp_force: 2.2550310308705166
  sensor_noise: 0.5602428432982614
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
    magnitude: 3.7544175350831246
    onset: 0.5
    duration: 1.4409915488883445
    rise: 0.38070415532700663
    off_axis_deg: 19.743906024929213
    tremor: 0.011369572581590149
  label: front
  faults: []
- name: cube-front-17
  object:
    shape: cube
    mass: 0.1120475516703687
    friction: 1.2280971263021727
  grasp_force: 2.1165429985074584
  sensor_noise: 1.905235678958906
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
    magnitude: 1.0661514914039247
    onset: 0.5
    duration: 1.1343577961137699
    rise: 0.24453799496385215
    off_axis_deg: 18.440135052842205
    tremor: 0.0347156310223687
  label: front
  faults: []
- name: cube-front-18
  object:
    shape: cube
    mass: 0.24305400766802754
    friction: 0.7698031984582856
  grasp_force: 1.8167826846271744
  sensor_noise: 0.6752729823230956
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
    magnitude: 1.1718301742460269
    onset: 0.5
    duration: 1.9708672591339087
    rise: 0.652003972844914
    off_axis_deg: 10.016178622979497
    tremor: 0.014450052809122092
  label: front
  faults: []
- name: cube-front-19
  object:
    shape: cube
    mass: 0.15308340441444174
    friction: 0.5435520436155986
  grasp_force: 2.2053257174398606
  sensor_noise: 1.3955049179520043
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
    magnitude: 3.1553876006624013
    onset: 0.5
    duration: 1.4831745897652489
    rise: 0.6411850277674578
    off_axis_deg: 14.213368795337571
    tremor: 0.07113075659331634
  label: front
  faults: []
- name: cube-front-20
  object:
    shape: cube
    mass: 0.16893981242058254
    friction: 0.8900272935438651
  grasp_force: 2.2948517506992636
  sensor_noise: 1.4259694915955028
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
    magnitude: 1.6950835365284873
    onset: 0.5
    duration: 1.258613331635912
    rise: 0.2782789932252808
    off_axis_deg: 18.556482449458603
    tremor: 0.06468798266535289
  label: front
  faults: []
- name: cube-front-21
  object:
    shape: cube
    mass: 0.05755543233876648
    friction: 1.0621356752141722
  grasp_force: 1.820056433202104
  sensor_noise: 0.8747257525957276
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
    magnitude: 1.7710253217506549
    onset: 0.5
    duration: 1.7967754171737718
    rise: 0.5162991249359284
    off_axis_deg: 0.7597909617533372
    tremor: 0.0025465037044021524
  label: front
  faults: []
- name: cube-front-22
  object:
    shape: cube
    mass: 0.18018481344324067
    friction: 0.5923519970258433
  grasp_force: 2.212799760677878
  sensor_noise: 1.6535836100229666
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
    magnitude: 3.9380323916413653
    onset: 0.5
    duration: 1.3429088385862697
    rise: 0.5360432880718689
    off_axis_deg: 4.7873399427367165
    tremor: 0.04147285911587018
  label: front
  faults: []
- name: cube-front-23
  object:
    shape: cube
    mass: 0.4119991897645393
    friction: 1.090721191495625
  grasp_force: 1.8987359248266922
  sensor_noise: 0.8753388674007025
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
    magnitude: 3.2258818769538347
    onset: 0.5
    duration: 2.113261144187346
    rise: 0.7156907126810099
    off_axis_deg: 2.067034325346977
    tremor: 0.06422237646637832
  label: front
  faults: []
- name: cube-up-0
  object:
    shape: cube
    mass: 0.08129674166369949
    friction: 0.8507669502830749
  grasp_force: 1.9406262853822414
  sensor_noise: 0.5970185242582926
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
    magnitude: 2.6618472155076365
    onset: 0.5
    duration: 1.6028550320415236
    rise: 0.7575824629614543
    off_axis_deg: 13.818021743985906
    tremor: 0.026775130688908088
  label: up
  faults: []
- name: cube-up-1
  object:
    shape: cube
    mass: 0.319717812661552
    friction: 1.1665245010556018
  grasp_force: 2.282489778932101
  sensor_noise: 1.36319477362365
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
    magnitude: 4.839797543962582
    onset: 0.5
    duration: 1.6118896096120905
    rise: 0.5855871410890008
    off_axis_deg: 6.647711379041368
    tremor: 0.05692324834541228
  label: up
  faults: []
- name: cube-up-2
  object:
    shape: cube
    mass: 0.33985866824279515
    friction: 0.8289530614617926
  grasp_force: 2.260640820109958
  sensor_noise: 1.9665125788539548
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
    magnitude: 3.7879875540157513
    onset: 0.5
    duration: 2.178323864484762
    rise: 0.7967687735926534
    off_axis_deg: 18.012903984959785
    tremor: 0.04796826777030596
  label: up
  faults: []
- name: cube-up-3
  object:
    shape: cube
    mass: 0.4573077357643072
    friction: 1.0511240651466887
  grasp_force: 1.8948602816675826
  sensor_noise: 1.2792923537907592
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
    magnitude: 4.888777079748934
    onset: 0.5
    duration: 1.2094628910671765
    rise: 0.29666383290750437
    off_axis_deg: 6.6585203966498385
    tremor: 0.010005009905636504
  label: up
  faults: []
- name: cube-up-4
  object:
    shape: cube
    mass: 0.4231905167334338
    friction: 1.2436950089908878
  grasp_force: 2.207252097351253
  sensor_noise: 1.8846655638701117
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
    magnitude: 3.403633715679726
    onset: 0.5
    duration: 1.957390598218677
    rise: 0.6695356224917899
    off_axis_deg: 16.99977153586157
    tremor: 0.012735230146026143
  label: up
  faults: []
- name: cube-up-5
  object:
    shape: cube
    mass: 0.15354485047927457
    friction: 1.079411976360289
  grasp_force: 1.984932565040832
  sensor_noise: 1.9008803840267707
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
    magnitude: 1.2752488687525823
    onset: 0.5
    duration: 1.3980988603208808
    rise: 0.3984890267311667
    off_axis_deg: 3.5660663559082306
    tremor: 0.033981337994992984
  label: up
  faults: []
- name: cube-up-6
  object:
    shape: cube
    mass: 0.09765310118598222
    friction: 1.1220830781534952
  grasp_force: 1.9326687930206452
  sensor_noise: 0.8430756406127411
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
    magnitude: 4.95352001390317
    onset: 0.5
    duration: 2.01219487860382
    rise: 0.7324888125940481
    off_axis_deg: 2.13776573622404
    tremor: 0.04209980591032109
  label: up
  faults: []
- name: cube-up-7
  object:
    shape: cube
    mass: 0.3649169909678512
    friction: 0.9679046624725596
  grasp_force: 1.801161248849459
  sensor_noise: 1.0204333362978697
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
    magnitude: 1.1640418132760786
    onset: 0.5
    duration: 1.5732484965844784
    rise: 0.7370774438686187
    off_axis_deg: 13.951867280292134
    tremor: 0.06631931698554026
  label: up
  faults: []
- name: cube-up-8
  object:
    shape: cube
    mass: 0.32766706538466944
    friction: 1.401035700552259
  grasp_force: 2.0082482012009626
  sensor_noise: 1.4753485431445705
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
    magnitude: 4.166801321893654
    onset: 0.5
    duration: 1.2834743702245879
    rise: 0.45886288342805015
    off_axis_deg: 7.829723585810877
    tremor: 0.028969121474580053
  label: up
  faults: []
- name: cube-up-9
  object:
    shape: cube
    mass: 0.0990875450202717
    friction: 0.9779696261964886
  grasp_force: 2.1468159745870716
  sensor_noise: 0.7226735501123285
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
    magnitude: 1.8000091363555484
    onset: 0.5
    duration: 2.2271064142987624
    rise: 0.7967426851100734
    off_axis_deg: 0.3860314323267833
    tremor: 0.04082640383321701
  label: up
  faults: []
- name: cube-up-10
  object:
    shape: cube
    mass: 0.07768183420882852
    friction: 0.7942021581453415
  grasp_force: 2.1833782043032364
  sensor_noise: 1.4143511239604456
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
    magnitude: 2.9537788667071476
    onset: 0.5
    duration: 1.6105502226639101
    rise: 0.7343360028971924
    off_axis_deg: 1.535807696106839
    tremor: 0.04231049079899473
  label: up
  faults: []
- name: cube-up-11
  object:
    shape: cube
    mass: 0.4633326494585147
    friction: 1.4855534476721741
  grasp_force: 2.1509313568749566
  sensor_noise: 0.6047451545705764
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
    magnitude: 3.5311767802667617
    onset: 0.5
    duration: 1.5165975152449316
    rise: 0.3047084437190911
    off_axis_deg: 18.209484994572435
    tremor: 0.038583572441531
  label: up
  faults: []
- name: cube-up-12
  object:
    shape: cube
    mass: 0.1743977205443062
    friction: 0.6200295938423154
  grasp_force: 2.151200849713786
  sensor_noise: 1.8599965098089484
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
    magnitude: 1.645015203437651
    onset: 0.5
    duration: 1.869147645743121
    rise: 0.6371154204970779
    off_axis_deg: 17.985184627774277
    tremor: 0.03824939772189533
  label: up
  faults: []
- name: cube-up-13
  object:
    shape: cube
    mass: 0.06758783514056271
    friction: 0.7714907671029484
  grasp_force: 2.094967842801568
  sensor_noise: 0.6885939558547238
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
    magnitude: 4.920203991924862
    onset: 0.5
    duration: 1.3011893938152093
    rise: 0.4099610210794794
    off_axis_deg: 8.72785910378369
    tremor: 0.051912947569311724
  label: up
  faults: []
- name: cube-up-14
  object:
    shape: cube
    mass: 0.1455170850200573
    friction: 1.3096048630071557
  grasp_force: 1.8033729077771388
  sensor_noise: 1.3974963320442901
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
    magnitude: 4.998748565094563
    onset: 0.5
    duration: 1.3914969799667767
    rise: 0.22252121390036217
    off_axis_deg: 4.777257770160599
    tremor: 0.010821756112006798
  label: up
  faults: []
- name: cube-up-15
  object:
    shape: cube
    mass: 0.06828295013112899
    friction: 0.7668559146490481
  grasp_force: 2.205404088539967
  sensor_noise: 0.8726427991727698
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
    magnitude: 4.969482541838104
    onset: 0.5
    duration: 1.9655652431017907
    rise: 0.7636902361891869
    off_axis_deg: 2.3348722324451843
    tremor: 0.027245011857708824
  label: up
  faults: []
- name: cube-up-16
  object:
    shape: cube
    mass: 0.3667631620682266
    friction: 0.8731421812278899
  grasp_force: 2.090174619488663
  sensor_noise: 1.53552352053818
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
    magnitude: 2.1769278969209864
    onset: 0.5
    duration: 1.5609584322189651
    rise: 0.30158657631912017
    off_axis_deg: 10.220590255091551
    tremor: 0.040476645439485426
  label: up
  faults: []
- name: cube-up-17
  object:
    shape: cube
    mass: 0.10431735048970628
    friction: 1.4032409817018343
  grasp_force: 1.7175218665817988
  sensor_noise: 1.626720883681675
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
    magnitude: 4.080864525979253
    onset: 0.5
    duration: 1.394398787262542
    rise: 0.37507918533953305
    off_axis_deg: 16.08366281003851
    tremor: 0.04952250627266527
  label: up
  faults: []
- name: cube-up-18
  object:
    shape: cube
    mass: 0.4831776299849714
    friction: 1.2153866620252027
  grasp_force: 2.2383577311288296
  sensor_noise: 1.0284946121651646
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
    magnitude: 3.748234076428552
    onset: 0.5
    duration: 1.5657906123565764
    rise: 0.6212487919745835
    off_axis_deg: 15.298438057103699
    tremor: 0.04348362259180661
  label: up
  faults: []
- name: cube-up-19
  object:
    shape: cube
    mass: 0.46266849989536957
    friction: 1.0106388814579668
  grasp_force: 2.2212921267510666
  sensor_noise: 0.9647271357797838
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
    magnitude: 3.224978520646434
    onset: 0.5
    duration: 1.2611238729881107
    rise: 0.4114840026182066
    off_axis_deg: 8.744199799532408
    tremor: 0.07134706415932121
  label: up
  faults: []
- name: cube-up-20
  object:
    shape: cube
    mass: 0.3461431975453296
    friction: 1.435082454933453
  grasp_force: 2.25257463276285
  sensor_noise: 0.6553733429964217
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
    magnitude: 3.954275741382296
    onset: 0.5
    duration: 1.4662271963909541
    rise: 0.35420746083709936
    off_axis_deg: 15.837829401385227
    tremor: 0.03838663478662395
  label: up
  faults: []
- name: cube-up-21
  object:
    shape: cube
    mass: 0.13767120066869123
    friction: 0.7851186246948451
  grasp_force: 2.035219572787957
  sensor_noise: 1.8330193117463256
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
    magnitude: 3.040530002893654
    onset: 0.5
    duration: 1.403910684457195
    rise: 0.213390861577914
    off_axis_deg: 18.266085354092496
    tremor: 0.004229984676830156
  label: up
  faults: []
- name: cube-up-22
  object:
    shape: cube
    mass: 0.23038894365509555
    friction: 1.2110885294004623
  grasp_force: 1.8220163890456442
  sensor_noise: 1.4963059004854722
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
    magnitude: 3.1193282879120465
    onset: 0.5
    duration: 1.5390622518261192
    rise: 0.3535236017376869
    off_axis_deg: 2.125212854915759
    tremor: 0.04362496182466915
  label: up
  faults: []
- name: cube-up-23
  object:
    shape: cube
    mass: 0.27239273699298455
    friction: 0.7142017582434215
  grasp_force: 1.7084213576034948
  sensor_noise: 1.6788055775092956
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
    magnitude: 2.9739068086560003
    onset: 0.5
    duration: 1.533213004485575
    rise: 0.47352211870154176
    off_axis_deg: 7.273910553141265
    tremor: 0.04541356488362424
  label: up
  faults: []
- name: cube-down-0
  object:
    shape: cube
    mass: 0.2992709899170144
    friction: 0.856756558352627
  grasp_force: 2.048792480766743
  sensor_noise: 1.0396973531972524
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
    magnitude: 2.443353789142883
    onset: 0.5
    duration: 1.282740928934205
    rise: 0.46518821483786704
    off_axis_deg: 1.3414008489993434
    tremor: 0.07285684084067888
  label: down
  faults: []
- name: cube-down-1
  object:
    shape: cube
    mass: 0.2633669092723741
    friction: 0.6393288536514686
  grasp_force: 2.08037675757947
  sensor_noise: 1.760745012870648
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
    magnitude: 2.6736649839350646
    onset: 0.5
    duration: 1.8531972079305603
    rise: 0.41152976311798883
    off_axis_deg: 18.543282726775935
    tremor: 0.06611395622070146
  label: down
  faults: []
- name: cube-down-2
  object:
    shape: cube
    mass: 0.2562651159650486
    friction: 0.8516870611863531
  grasp_force: 1.7362550788307793
  sensor_noise: 1.573909483170913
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
    magnitude: 4.042158436909783
    onset: 0.5
    duration: 1.72066355991661
    rise: 0.3185626310935149
    off_axis_deg: 9.9296914386053
    tremor: 0.04851892046978185
  label: down
  faults: []
- name: cube-down-3
  object:
    shape: cube
    mass: 0.33341251956440776
    friction: 0.7626027336514851
  grasp_force: 1.8827003842064813
  sensor_noise: 0.9669053961595215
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
    magnitude: 4.413022366329578
    onset: 0.5
    duration: 1.907295665900051
    rise: 0.5855935831220638
    off_axis_deg: 12.329091660052887
    tremor: 0.007064038901061363
  label: down
  faults: []
- name: cube-down-4
  object:
    shape: cube
    mass: 0.21849655820114194
    friction: 0.950422845879015
  grasp_force: 2.1132084397090227
  sensor_noise: 1.7287533818231031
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
    magnitude: 4.234047205956644
    onset: 0.5
    duration: 1.60374935776495
    rise: 0.4832531710691758
    off_axis_deg: 4.938729907794164
    tremor: 0.007904259240497646
  label: down
  faults: []
- name: cube-down-5
  object:
    shape: cube
    mass: 0.1841165369729057
    friction: 0.9613186627794383
  grasp_force: 2.144295121933504
  sensor_noise: 1.8059784639777656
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
    magnitude: 2.2350587882882293
    onset: 0.5
    duration: 1.6170085500926075
    rise: 0.4498906087115766
    off_axis_deg: 7.488829792447493
    tremor: 0.01955761864644469
  label: down
  faults: []
- name: cube-down-6
  object:
    shape: cube
    mass: 0.38691049685216905
    friction: 0.7562844403889871
  grasp_force: 2.136771175721816
  sensor_noise: 1.476414897037466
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
    magnitude: 4.206220784983037
    onset: 0.5
    duration: 1.4136671967867975
    rise: 0.39034682206614213
    off_axis_deg: 16.744404114093236
    tremor: 0.05263361496063276
  label: down
  faults: []
- name: cube-down-7
  object:
    shape: cube
    mass: 0.09223543228019751
    friction: 0.9606158854543699
  grasp_force: 1.816107325487877
  sensor_noise: 1.2198602698321892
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
    magnitude: 1.3368095723846323
    onset: 0.5
    duration: 1.4079781879145123
    rise: 0.23309198927576008
    off_axis_deg: 14.245414477618723
    tremor: 0.013267699195886041
  label: down
  faults: []
- name: cube-down-8
  object:
    shape: cube
    mass: 0.29933449226738246
    friction: 1.2109818952830016
  grasp_force: 2.2031301479823298
  sensor_noise: 1.1586696097664093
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
    magnitude: 4.916863605196671
    onset: 0.5
    duration: 2.1676689507019784
    rise: 0.7948951022335664
    off_axis_deg: 6.976774142517113
    tremor: 0.013550740645963604
  label: down
  faults: []
- name: cube-down-9
  object:
    shape: cube
    mass: 0.13995592401285922
    friction: 1.416483626192805
  grasp_force: 1.732144091140653
  sensor_noise: 1.1304375538837952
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
    magnitude: 1.8630415900816981
    onset: 0.5
    duration: 1.5903709169118838
    rise: 0.702796581960554
    off_axis_deg: 4.907343766562704
    tremor: 0.05663235745064099
  label: down
  faults: []
- name: cube-down-10
  object:
    shape: cube
    mass: 0.3311681788814868
    friction: 0.5901765340954431
  grasp_force: 1.7909659483997609
  sensor_noise: 1.3845054117438986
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
    magnitude: 3.889748761869366
    onset: 0.5
    duration: 1.4867184254478731
    rise: 0.5257749301617122
    off_axis_deg: 10.70817946478108
    tremor: 0.06595835972368837
  label: down
  faults: []
- name: cube-down-11
  object:
    shape: cube
    mass: 0.48277773919606176
    friction: 1.2577839213987658
  grasp_force: 2.225712310692234
  sensor_noise: 0.8044270428452526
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
    magnitude: 4.898072620855067
    onset: 0.5
    duration: 1.722572612002411
    rise: 0.49174029893195803
    off_axis_deg: 3.013240191162656
    tremor: 0.030761882226467144
  label: down
  faults: []
- name: cube-down-12
  object:
    shape: cube
    mass: 0.1346265961388853
    friction: 1.3265260424570045
  grasp_force: 1.79239659911616
  sensor_noise: 1.1573564758409967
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
    magnitude: 3.011079983033671
    onset: 0.5
    duration: 1.8778480136872446
    rise: 0.4925317598269765
    off_axis_deg: 0.9122404400239303
    tremor: 0.01478999521134959
  label: down
  faults: []
- name: cube-down-13
  object:
    shape: cube
    mass: 0.14029727930077085
    friction: 0.9489373061439544
  grasp_force: 2.2492508959986544
  sensor_noise: 1.5937533272824864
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
    magnitude: 2.3481978384461737
    onset: 0.5
    duration: 1.8321958314015176
    rise: 0.46643923281616023
    off_axis_deg: 12.904045271304964
    tremor: 0.05631311188243807
  label: down
  faults: []
- name: cube-down-14
  object:
    shape: cube
    mass: 0.45176493531929024
    friction: 0.5519961179088638
  grasp_force: 2.1859254451510464
  sensor_noise: 1.9816291499293168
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
    magnitude: 1.300513225969853
    onset: 0.5
    duration: 1.366676223493405
    rise: 0.49927488243941703
    off_axis_deg: 18.176326641582214
    tremor: 0.014320308236558032
  label: down
  faults: []
- name: cube-down-15
  object:
    shape: cube
    mass: 0.39743593567298885
    friction: 1.2562694559138206
  grasp_force: 1.9426839156827738
  sensor_noise: 0.8417499318748185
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
    magnitude: 2.1478741196449427
    onset: 0.5
    duration: 1.5157242270474307
    rise: 0.2704998485847172
    off_axis_deg: 16.603550818692135
    tremor: 0.03860530540247131
  label: down
  faults: []
- name: cube-down-16
  object:
    shape: cube
    mass: 0.10335462338043054
    friction: 1.322440791956602
  grasp_force: 2.0017048056277877
  sensor_noise: 1.166353193565581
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
    magnitude: 1.1501601931744587
    onset: 0.5
    duration: 1.5708471165909597
    rise: 0.6441601519792963
    off_axis_deg: 0.6691438557881213
    tremor: 0.02036380621848794
  label: down
  faults: []
- name: cube-down-17
  object:
    shape: cube
    mass: 0.259422481294249
    friction: 0.6848313009835133
  grasp_force: 1.7210632290395913
  sensor_noise: 0.6193943661015726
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
    magnitude: 2.7697250682604775
    onset: 0.5
    duration: 1.3361914092033391
    rise: 0.41217390564044504
    off_axis_deg: 9.780548968380952
    tremor: 0.05085106736518519
  label: down
  faults: []
- name: cube-down-18
  object:
    shape: cube
    mass: 0.20543718321122134
    friction: 1.021014960742135
  grasp_force: 1.8134841820632277
  sensor_noise: 1.0477225042058733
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
    magnitude: 3.6966036562111264
    onset: 0.5
    duration: 1.772516913541581
    rise: 0.4284292282482012
    off_axis_deg: 6.383404853358872
    tremor: 0.05377552300908302
  label: down
  faults: []
- name: cube-down-19
  object:
    shape: cube
    mass: 0.16288031526341407
    friction: 1.3793440543548732
  grasp_force: 1.7760333841638924
  sensor_noise: 1.3969138768202976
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
    magnitude: 2.2819268732991143
    onset: 0.5
    duration: 1.407429647127516
    rise: 0.3404724021508915
    off_axis_deg: 3.8069429546205247
    tremor: 0.04194807666733972
  label: down
  faults: []
- name: cube-down-20
  object:
    shape: cube
    mass: 0.4537236771065313
    friction: 1.4743770254727881
  grasp_force: 1.7629055983924868
  sensor_noise: 0.6221159150205517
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
    magnitude: 4.8011232847935315
    onset: 0.5
    duration: 1.7401542519220599
    rise: 0.43133216275572944
    off_axis_deg: 7.013902307256636
    tremor: 0.07641343157962031
  label: down
  faults: []
- name: cube-down-21
  object:
    shape: cube
    mass: 0.4493000817790399
    friction: 0.902494551783139
  grasp_force: 2.2697224696052736
  sensor_noise: 1.7215033822885168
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
    magnitude: 4.0622001077021
    onset: 0.5
    duration: 2.0763865406121695
    rise: 0.6208850689519507
    off_axis_deg: 14.412352348148277
    tremor: 0.05346107455422464
  label: down
  faults: []
- name: cube-down-22
  object:
    shape: cube
    mass: 0.25827237708771456
    friction: 1.459426731934684
  grasp_force: 1.8644799357248172
  sensor_noise: 1.810371137502003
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
    magnitude: 1.9198117138978805
    onset: 0.5
    duration: 1.3012062208291546
    rise: 0.34306654384881535
    off_axis_deg: 17.940371244960374
    tremor: 0.05865293327926653
  label: down
  faults: []
- name: cube-down-23
  object:
    shape: cube
    mass: 0.1650725345417264
    friction: 0.6608810366847336
  grasp_force: 2.1214841084349203
  sensor_noise: 0.7134599987802832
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
    magnitude: 1.4964913899730612
    onset: 0.5
    duration: 2.0186815524847646
    rise: 0.7505466012189006
    off_axis_deg: 4.275772513538179
    tremor: 0.05150929859036686
  label: down
  faults: []
- name: cube-joint_grasp-0
  object:
    shape: cube
    mass: 0.4624439703113966
    friction: 1.3355902572879748
  grasp_force: 2.0689340690317777
  sensor_noise: 1.2422967220664525
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.27128355343768795
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07629238389365098
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-1
  object:
    shape: cube
    mass: 0.39316526843680183
    friction: 1.1530877084831461
  grasp_force: 1.9859658558869304
  sensor_noise: 1.6093635167021172
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2389554512102616
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04074676727102909
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-2
  object:
    shape: cube
    mass: 0.07203716414183446
    friction: 0.696723040014566
  grasp_force: 2.282371011651871
  sensor_noise: 1.4498002627943787
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.25004414096371264
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09643561574420716
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-3
  object:
    shape: cube
    mass: 0.08062352428432354
    friction: 0.8223810499199165
  grasp_force: 1.9516131595069068
  sensor_noise: 0.8679094138896989
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4255190672444755
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04116380089260087
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-4
  object:
    shape: cube
    mass: 0.26897588347550977
    friction: 1.469687783087708
  grasp_force: 1.9948153865708727
  sensor_noise: 0.8554737831003986
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.33827755805765647
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0886270665959912
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-5
  object:
    shape: cube
    mass: 0.2100151873192157
    friction: 0.5755311058145477
  grasp_force: 1.9526249401918625
  sensor_noise: 1.70610714867993
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.16163263209784537
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04426885705374347
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-6
  object:
    shape: cube
    mass: 0.1387327190867019
    friction: 1.4028889370621107
  grasp_force: 2.2022463495035214
  sensor_noise: 0.7060489710723066
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1505406272864286
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.038431358752902364
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-7
  object:
    shape: cube
    mass: 0.3936867599623265
    friction: 0.5870072208003795
  grasp_force: 2.0391389557708117
  sensor_noise: 1.5564079481769442
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.46721253774549076
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09743684622544185
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-8
  object:
    shape: cube
    mass: 0.24511512648336264
    friction: 1.3537308958488723
  grasp_force: 2.2923253523232985
  sensor_noise: 1.9885950637216108
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.43809199476256855
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06925002627258675
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-9
  object:
    shape: cube
    mass: 0.09652109657803828
    friction: 1.0522439586920775
  grasp_force: 1.7062032093427497
  sensor_noise: 1.6959141175619183
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17562638412200937
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05807120542146994
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-10
  object:
    shape: cube
    mass: 0.10909589085545296
    friction: 1.3055362910701542
  grasp_force: 1.9671608087434227
  sensor_noise: 1.072754348679266
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.12075614155429322
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07585291545838381
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-11
  object:
    shape: cube
    mass: 0.06347183729289545
    friction: 0.7985089156637455
  grasp_force: 2.1939372070111176
  sensor_noise: 1.1938115295833833
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2170145765122171
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08831976216702546
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-12
  object:
    shape: cube
    mass: 0.15175238994412357
    friction: 1.4845081404401932
  grasp_force: 1.8742396576300093
  sensor_noise: 0.8476568094578287
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4583534164893551
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.021471967970055017
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-13
  object:
    shape: cube
    mass: 0.4461434268261734
    friction: 1.05884405230367
  grasp_force: 2.1828437131705893
  sensor_noise: 1.132482227823207
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2012990391965886
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05546538970260982
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-14
  object:
    shape: cube
    mass: 0.13612862952340885
    friction: 0.536331669970861
  grasp_force: 1.9040545674719398
  sensor_noise: 1.4539953298588402
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19372605431463824
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.028580545883864945
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-15
  object:
    shape: cube
    mass: 0.37860032182529585
    friction: 0.5149923233431583
  grasp_force: 2.2168274172949736
  sensor_noise: 0.5188371726634629
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19386567192665224
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.055387967939858354
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-16
  object:
    shape: cube
    mass: 0.16532054971648713
    friction: 1.0246305464916121
  grasp_force: 2.1628522575208105
  sensor_noise: 1.2414823918659188
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2874447273280508
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0690908603376062
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-17
  object:
    shape: cube
    mass: 0.1973658030312483
    friction: 0.9125695027675051
  grasp_force: 1.943028992886089
  sensor_noise: 0.8986263816984492
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.31382657056138175
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09928457542767637
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-18
  object:
    shape: cube
    mass: 0.32934221370230893
    friction: 0.5955988365254502
  grasp_force: 1.8522103833987043
  sensor_noise: 1.2448196786512047
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1453592080204417
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07141027618115764
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-19
  object:
    shape: cube
    mass: 0.3603741670970148
    friction: 1.1207801498093626
  grasp_force: 2.0295332621832873
  sensor_noise: 0.8938449089999014
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24766863196665515
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04035098633036126
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-20
  object:
    shape: cube
    mass: 0.2698603724170957
    friction: 1.3695864633624626
  grasp_force: 1.9110801433986908
  sensor_noise: 1.5675424822855235
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2687569406662673
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05728315855992548
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-21
  object:
    shape: cube
    mass: 0.46860631689613536
    friction: 0.7735368729910217
  grasp_force: 2.2308863869933226
  sensor_noise: 0.6472132614243088
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.39856807381347215
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.048994516721290224
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-22
  object:
    shape: cube
    mass: 0.44102591790595513
    friction: 0.592578933059223
  grasp_force: 2.1866639158628844
  sensor_noise: 1.7449671160785498
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4910238765966114
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07837515304577967
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-23
  object:
    shape: cube
    mass: 0.13567787971933637
    friction: 1.1946234794847164
  grasp_force: 1.8867859211478304
  sensor_noise: 1.9775219480816835
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4270991232388537
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06517879910057832
  label: joint_grasp
  faults: []
- name: cube-twist-0
  object:
    shape: cube
    mass: 0.09095732840769542
    friction: 0.8721372695770637
  grasp_force: 2.061000847964431
  sensor_noise: 1.9155339071662776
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
    magnitude: 0.03244185781702941
    onset: 0.5
    duration: 1.509464356203297
    rise: 0.31971788130487605
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-1
  object:
    shape: cube
    mass: 0.4966718453214404
    friction: 0.781349468473451
  grasp_force: 2.138893054862728
  sensor_noise: 0.7433195684744971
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
    magnitude: 0.028397554106504
    onset: 0.5
    duration: 1.065962383435308
    rise: 0.22565576979302257
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-2
  object:
    shape: cube
    mass: 0.3158219797965028
    friction: 0.8501207300078754
  grasp_force: 1.704883934364437
  sensor_noise: 0.8022588722925854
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
    magnitude: 0.012516561548900839
    onset: 0.5
    duration: 1.2182613726962634
    rise: 0.5251734437675109
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-3
  object:
    shape: cube
    mass: 0.07891344515143128
    friction: 1.3163966171417192
  grasp_force: 2.062245090632551
  sensor_noise: 0.7856244966460632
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
    magnitude: 0.015884615467617463
    onset: 0.5
    duration: 0.9756600855128721
    rise: 0.28247317019478463
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-4
  object:
    shape: cube
    mass: 0.24429902986674645
    friction: 1.4260778882892506
  grasp_force: 2.2699656828467116
  sensor_noise: 1.9516110025412101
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
    magnitude: 0.02045695467933116
    onset: 0.5
    duration: 1.429559702270687
    rise: 0.5088912201581766
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-5
  object:
    shape: cube
    mass: 0.18748827102746296
    friction: 1.1907883931428536
  grasp_force: 1.8963322545083223
  sensor_noise: 1.8157796035882985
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
    magnitude: 0.02113603008106131
    onset: 0.5
    duration: 1.3347531786806877
    rise: 0.2850435070847256
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-6
  object:
    shape: cube
    mass: 0.10307108613753721
    friction: 0.559484279660646
  grasp_force: 1.7625752989198378
  sensor_noise: 1.5339715573866726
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
    magnitude: 0.022956688347376755
    onset: 0.5
    duration: 1.040155568060724
    rise: 0.3855211545514016
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-7
  object:
    shape: cube
    mass: 0.09527196784588776
    friction: 0.705123884592658
  grasp_force: 2.0062379521243576
  sensor_noise: 0.9522046834371846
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
    magnitude: 0.027930856987565325
    onset: 0.5
    duration: 1.4711439256154077
    rise: 0.33706491905443176
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-8
  object:
    shape: cube
    mass: 0.09249163713289338
    friction: 0.6278842700403795
  grasp_force: 1.8149998382949497
  sensor_noise: 1.731961471436175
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
    magnitude: 0.0249299177482821
    onset: 0.5
    duration: 1.2416057430614373
    rise: 0.5422609481496095
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-9
  object:
    shape: cube
    mass: 0.3419347677725807
    friction: 0.6823043789693883
  grasp_force: 2.191295633501573
  sensor_noise: 0.7733072057084307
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
    magnitude: 0.03535103757602028
    onset: 0.5
    duration: 1.3739514539682722
    rise: 0.2850019382275574
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-10
  object:
    shape: cube
    mass: 0.32683035315308223
    friction: 0.9643067916018876
  grasp_force: 2.1096962053480777
  sensor_noise: 0.8586141018866678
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
    magnitude: 0.02869135730080529
    onset: 0.5
    duration: 1.0557544248679052
    rise: 0.3418624854317998
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-11
  object:
    shape: cube
    mass: 0.3767782491172241
    friction: 1.3655911586931093
  grasp_force: 1.9308604770936535
  sensor_noise: 1.011983301026148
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
    magnitude: 0.03418391243005688
    onset: 0.5
    duration: 1.078892377822344
    rise: 0.2496019151351029
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-12
  object:
    shape: cube
    mass: 0.48413452804495455
    friction: 0.9758365814397922
  grasp_force: 2.0419282374999983
  sensor_noise: 0.9850667956835985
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
    magnitude: 0.017886315344546454
    onset: 0.5
    duration: 1.4669304113989927
    rise: 0.4931892087216124
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-13
  object:
    shape: cube
    mass: 0.4938808818710717
    friction: 0.8757431508605455
  grasp_force: 1.8085879520718473
  sensor_noise: 1.8782776301023345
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
    magnitude: 0.039157253799883315
    onset: 0.5
    duration: 1.4014392799927589
    rise: 0.2310035914681631
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-14
  object:
    shape: cube
    mass: 0.20674780236024254
    friction: 0.9997472346304472
  grasp_force: 1.7880345524280183
  sensor_noise: 1.3845849543422606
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
    magnitude: 0.013260017258974723
    onset: 0.5
    duration: 1.688435920330652
    rise: 0.5363183437268593
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-15
  object:
    shape: cube
    mass: 0.15080484669230185
    friction: 0.8613119119446387
  grasp_force: 1.716562611228237
  sensor_noise: 1.0662296323388105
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
    magnitude: 0.03781397019813336
    onset: 0.5
    duration: 1.3165035108949166
    rise: 0.2257582723902677
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-16
  object:
    shape: cube
    mass: 0.4896981655325397
    friction: 0.949000066566205
  grasp_force: 2.07639167719866
  sensor_noise: 1.2692307166731316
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
    magnitude: 0.03395115771656182
    onset: 0.5
    duration: 1.2114028622034734
    rise: 0.42079005465158276
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-17
  object:
    shape: cube
    mass: 0.3803278616042835
    friction: 1.240411029811575
  grasp_force: 1.9527428092129835
  sensor_noise: 0.8302275941933344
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
    magnitude: 0.03424645997657973
    onset: 0.5
    duration: 1.427776901129277
    rise: 0.25993248820904274
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-18
  object:
    shape: cube
    mass: 0.14120002974937212
    friction: 1.0451144394573517
  grasp_force: 2.080380872620346
  sensor_noise: 0.6748890118470675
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
    magnitude: 0.029859679800639208
    onset: 0.5
    duration: 1.199334783288812
    rise: 0.2787492466820817
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-19
  object:
    shape: cube
    mass: 0.36847306570868227
    friction: 1.0848004630207506
  grasp_force: 1.7948902912835698
  sensor_noise: 0.5860624925385192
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
    magnitude: 0.03710710196375542
    onset: 0.5
    duration: 1.3620524566184846
    rise: 0.4712264020664747
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-20
  object:
    shape: cube
    mass: 0.4555807953444059
    friction: 1.499554317467425
  grasp_force: 2.0335436314997066
  sensor_noise: 0.9818707451798242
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
    magnitude: 0.037367093355919465
    onset: 0.5
    duration: 1.0544491298696286
    rise: 0.432164541722327
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-21
  object:
    shape: cube
    mass: 0.27945232536606884
    friction: 1.4873059224868488
  grasp_force: 2.174687574314457
  sensor_noise: 1.5820115448522838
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
    magnitude: 0.011202485509825914
    onset: 0.5
    duration: 1.377438316723095
    rise: 0.3132129486506502
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-22
  object:
    shape: cube
    mass: 0.42295049113796446
    friction: 0.6286261070223076
  grasp_force: 1.7704657582195518
  sensor_noise: 0.7560590670687588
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
    magnitude: 0.021480479997679998
    onset: 0.5
    duration: 1.6079129070800104
    rise: 0.4229949910208034
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-23
  object:
    shape: cube
    mass: 0.3841138135421612
    friction: 1.024159182361667
  grasp_force: 1.8103551680941394
  sensor_noise: 0.6090315409052652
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
    magnitude: 0.03706248285561863
    onset: 0.5
    duration: 1.415692698385865
    rise: 0.39402906560613393
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-bump-0
  object:
    shape: cube
    mass: 0.46170184997991826
    friction: 0.7709644746441788
  grasp_force: 1.9310818590415901
  sensor_noise: 1.2174085973136664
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
    magnitude: 7.375596138391783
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
    mass: 0.11594335627000175
    friction: 1.0335456411313182
  grasp_force: 1.987158482687931
  sensor_noise: 0.9742481467646136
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
    magnitude: 3.3858848919430304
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
    mass: 0.18569995714886173
    friction: 0.8923340035009164
  grasp_force: 1.8720283382125067
  sensor_noise: 1.0383686939462644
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
    magnitude: 5.763426572880814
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
    mass: 0.1544983567727185
    friction: 0.5895023872901839
  grasp_force: 1.7704698852234042
  sensor_noise: 1.123372284884743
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
    magnitude: 7.988799355884866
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
    mass: 0.21152720207839093
    friction: 0.7371785493144531
  grasp_force: 2.0759277328794306
  sensor_noise: 0.9072585442591661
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
    magnitude: 8.813898124248858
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
    mass: 0.24404739952456017
    friction: 0.8190775392624811
  grasp_force: 1.8740524863571741
  sensor_noise: 1.3829796280232718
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
    magnitude: 9.997185197580968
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
    mass: 0.3051524445690073
    friction: 1.3171766816968433
  grasp_force: 1.7083095649001652
  sensor_noise: 1.9851611948498358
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
    magnitude: 8.835629770357217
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
    mass: 0.49206974806412357
    friction: 1.0814234801147677
  grasp_force: 2.2102123457921974
  sensor_noise: 0.6065602107543773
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
    magnitude: 8.945039427914583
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
    mass: 0.11268436361064399
    friction: 0.5396686490052013
  grasp_force: 1.8869746097490283
  sensor_noise: 1.2173207921931588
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
    magnitude: 4.308071104020421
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
    mass: 0.32384341403181705
    friction: 0.5354758184566384
  grasp_force: 2.280344487521326
  sensor_noise: 1.8635787927022711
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
    magnitude: 5.888576797062898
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
    mass: 0.2034907757501797
    friction: 0.9862021765744813
  grasp_force: 2.273356705683433
  sensor_noise: 1.5019505527536707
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
    magnitude: 7.6444961801551665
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
    mass: 0.49844302373256
    friction: 0.6032462280005239
  grasp_force: 2.2323973867342497
  sensor_noise: 0.9967794480844385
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
    magnitude: 3.544933822000269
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
    mass: 0.17985606255294312
    friction: 0.5848734629638747
  grasp_force: 2.1670718917870158
  sensor_noise: 1.4944959127802502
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
    magnitude: 8.749658220432444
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
    mass: 0.20242852021945767
    friction: 1.010438539028113
  grasp_force: 2.0373846881579323
  sensor_noise: 1.2091698287518997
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
    magnitude: 4.233993939288425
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
    mass: 0.3772859316173777
    friction: 0.7265381492939708
  grasp_force: 1.7482350333683405
  sensor_noise: 0.8886470852859114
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
    magnitude: 7.945962209714266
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
    mass: 0.29837582149986613
    friction: 1.4258887478094942
  grasp_force: 2.0216493773461357
  sensor_noise: 0.9576296761040475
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
    magnitude: 9.231921436302894
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-16
  object:
    shape: cube
    mass: 0.06334443432771329
    friction: 0.6943099119758198
  grasp_force: 2.16221020913597
  sensor_noise: 0.9671607889313385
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
    magnitude: 3.5795422835700688
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-17
  object:
    shape: cube
    mass: 0.08886707841624902
    friction: 0.8116880567301851
  grasp_force: 2.1211590386083863
  sensor_noise: 1.7805519469523534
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
    magnitude: 4.815102706944819
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-18
  object:
    shape: cube
    mass: 0.2117154117354053
    friction: 1.245256413522095
  grasp_force: 2.0715998364970973
  sensor_noise: 1.3349319033753613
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
    magnitude: 6.865029571077266
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-19
  object:
    shape: cube
    mass: 0.0941406529800125
    friction: 0.6205546773724677
  grasp_force: 1.961742053624347
  sensor_noise: 0.5309034430660351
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
    magnitude: 5.4516886626010885
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-20
  object:
    shape: cube
    mass: 0.26405196258007324
    friction: 1.4847431056038864
  grasp_force: 2.049549200766404
  sensor_noise: 0.7439083261344996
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
    magnitude: 6.419847285149206
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-21
  object:
    shape: cube
    mass: 0.3674927741723577
    friction: 1.208265621882393
  grasp_force: 1.8936874006180757
  sensor_noise: 1.7396605655736181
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
    magnitude: 6.494532478774136
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-22
  object:
    shape: cube
    mass: 0.06693876717496781
    friction: 0.9580071996590143
  grasp_force: 1.7929855402332284
  sensor_noise: 1.4592988128339195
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
    magnitude: 7.508705351544652
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-23
  object:
    shape: cube
    mass: 0.20244198426430543
    friction: 0.7327299346739021
  grasp_force: 1.7508379506239764
  sensor_noise: 1.0070344478573696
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
    magnitude: 6.792026529633803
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
    mass: 0.08133402097649318
    friction: 1.3185410012718304
  grasp_force: 1.9357488317275002
  sensor_noise: 0.6180279615611658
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
    magnitude: 4.700439000597102
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.342123135296499
    tremor: 0.028375060554234218
    rate: 4.305963898804559
  label: back
  faults: []
- name: cube-insist-1
  object:
    shape: cube
    mass: 0.16158170882717582
    friction: 0.5614934444775903
  grasp_force: 2.210541654740501
  sensor_noise: 1.5387548061106298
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
    magnitude: 6.93985422578778
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.33539454458542
    tremor: 0.0438134163102693
    rate: 6.754299255046299
  label: back
  faults: []
- name: cube-insist-2
  object:
    shape: cube
    mass: 0.14735817528916667
    friction: 1.0690411192783102
  grasp_force: 1.9996479245381098
  sensor_noise: 1.6936432515653799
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
    magnitude: 6.712219714941066
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.715755360006854
    tremor: 0.006708727784626429
    rate: 8.532964550661383
  label: back
  faults: []
- name: cube-insist-3
  object:
    shape: cube
    mass: 0.45286003203991115
    friction: 1.005191571137559
  grasp_force: 2.2807218462232375
  sensor_noise: 0.6235863271977862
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
    magnitude: 6.4406009254197185
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.44653449213817975
    tremor: 0.07673092115651346
    rate: 2.46675480479231
  label: back
  faults: []
- name: cube-insist-4
  object:
    shape: cube
    mass: 0.0538648684005598
    friction: 1.2784871087569225
  grasp_force: 2.1534690891639334
  sensor_noise: 1.4419301770781348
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
    magnitude: 6.797026074408217
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.74125766372205
    tremor: 0.07071828094844249
    rate: 6.749572136569855
  label: back
  faults: []
- name: cube-insist-5
  object:
    shape: cube
    mass: 0.24540331275436517
    friction: 0.5689889315926276
  grasp_force: 2.1545575892079323
  sensor_noise: 0.9307977333703795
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
    magnitude: 5.103507492603892
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.0319776889004535
    tremor: 0.012636379078661957
    rate: 5.891225610058117
  label: back
  faults: []
- name: cube-insist-6
  object:
    shape: cube
    mass: 0.3496688792701623
    friction: 1.0378842366190602
  grasp_force: 1.8197144635311913
  sensor_noise: 1.6372901961973356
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
    magnitude: 6.751898660430994
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.465303043930371
    tremor: 0.07153743078877135
    rate: 8.523216982628512
  label: back
  faults: []
- name: cube-insist-7
  object:
    shape: cube
    mass: 0.18172186644583743
    friction: 1.1885079367315095
  grasp_force: 2.060594175633156
  sensor_noise: 1.3879365212819992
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
    magnitude: 5.092802957453663
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.2502314492570354
    tremor: 0.034323949916434636
    rate: 4.793222672057932
  label: back
  faults: []
- name: cube-insist-8
  object:
    shape: cube
    mass: 0.3796353687875954
    friction: 1.0838685840126931
  grasp_force: 2.273590447170087
  sensor_noise: 0.6695449112741003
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
    magnitude: 4.322353100624217
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.577854396565513
    tremor: 0.021758403911474284
    rate: 5.988751321963799
  label: back
  faults: []
- name: cube-insist-9
  object:
    shape: cube
    mass: 0.20415292167813093
    friction: 1.2673606746224282
  grasp_force: 2.2235245892307574
  sensor_noise: 1.9517799388971195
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
    magnitude: 4.941043487854488
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.651266662951535
    tremor: 0.04808389678223069
    rate: 5.554148017308569
  label: back
  faults: []
- name: cube-insist-10
  object:
    shape: cube
    mass: 0.4565627740710753
    friction: 0.6820029444412782
  grasp_force: 2.1967264343333133
  sensor_noise: 1.7559882979610377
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
    magnitude: 5.4781783711996255
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.133848619515767
    tremor: 0.05493208478759933
    rate: 9.82133693977312
  label: back
  faults: []
- name: cube-insist-11
  object:
    shape: cube
    mass: 0.18005021066376625
    friction: 1.2416463955941985
  grasp_force: 2.267836583991729
  sensor_noise: 1.2956036849518275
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
    magnitude: 4.987715933135039
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.346287649003453
    tremor: 0.01890458202633319
    rate: 6.6538091531777654
  label: back
  faults: []
- name: cube-insist-12
  object:
    shape: cube
    mass: 0.18510466073005843
    friction: 1.2805940593832341
  grasp_force: 2.1659541037379713
  sensor_noise: 0.857691812070694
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
    magnitude: 7.857857760712037
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.038719755422296
    tremor: 0.033022973266142897
    rate: 5.132994936505528
  label: back
  faults: []
- name: cube-insist-13
  object:
    shape: cube
    mass: 0.43386668891432384
    friction: 1.28734523079922
  grasp_force: 1.9703994728310976
  sensor_noise: 1.7224178691372494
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
    magnitude: 4.148191575040364
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.690800547759245
    tremor: 0.07172409381892104
    rate: 4.759583281071821
  label: back
  faults: []
- name: cube-insist-14
  object:
    shape: cube
    mass: 0.09008617481311376
    friction: 1.2952742922313654
  grasp_force: 1.9959314710511484
  sensor_noise: 0.8603334699828868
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
    magnitude: 7.631243330532477
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.51409083166278
    tremor: 0.04932282778452849
    rate: 4.46863614838691
  label: back
  faults: []
- name: cube-insist-15
  object:
    shape: cube
    mass: 0.3972244882816232
    friction: 1.3411750271306528
  grasp_force: 1.9292879959313742
  sensor_noise: 1.0510933075973108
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
    magnitude: 4.138120629722356
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.112285638464027
    tremor: 0.0023659968880116455
    rate: 3.784632989219501
  label: back
  faults: []
- name: cube-insist-16
  object:
    shape: cube
    mass: 0.3401408118676377
    friction: 1.0846725518236715
  grasp_force: 2.2173042908087433
  sensor_noise: 0.9738112826688234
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
    magnitude: 6.0041690854711325
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.970371049639634
    tremor: 0.051702470116695
    rate: 8.359881780365576
  label: back
  faults: []
- name: cube-insist-17
  object:
    shape: cube
    mass: 0.314538265424398
    friction: 1.4966109193587651
  grasp_force: 2.158242990912647
  sensor_noise: 1.588241573001938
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
    magnitude: 7.725895517149583
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.6327429984818544
    tremor: 0.033923816976290024
    rate: 4.682917024423022
  label: back
  faults: []
- name: cube-insist-18
  object:
    shape: cube
    mass: 0.4546339785716043
    friction: 0.5742975683521316
  grasp_force: 1.9955627700047622
  sensor_noise: 1.6588604354427336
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
    magnitude: 5.357379570180214
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.262945027791764
    tremor: 0.026957777656045092
    rate: 2.3872198096528896
  label: back
  faults: []
- name: cube-insist-19
  object:
    shape: cube
    mass: 0.3781662642438036
    friction: 0.8694061330751057
  grasp_force: 2.112116556340004
  sensor_noise: 1.2615838952200085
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
    magnitude: 6.281948603618293
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.640924832311125
    tremor: 0.03137548861264059
    rate: 2.94429830813516
  label: back
  faults: []
- name: cube-insist-20
  object:
    shape: cube
    mass: 0.4365837402416038
    friction: 1.1080581779125642
  grasp_force: 2.111607044007416
  sensor_noise: 0.7177732308593985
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
    magnitude: 5.228588906193247
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.786507220765081
    tremor: 0.009795334650524028
    rate: 5.108185690498169
  label: back
  faults: []
- name: cube-insist-21
  object:
    shape: cube
    mass: 0.19295801812477137
    friction: 0.8989069959051059
  grasp_force: 1.948915853995001
  sensor_noise: 1.594415167460669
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
    magnitude: 5.3845029221599905
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.2751021888413203
    tremor: 0.060846207054712685
    rate: 3.9130773741433824
  label: back
  faults: []
- name: cube-insist-22
  object:
    shape: cube
    mass: 0.16579600143608775
    friction: 0.8320696304513457
  grasp_force: 1.8867346055270595
  sensor_noise: 1.2142062439608567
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
    magnitude: 6.603427767913534
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.86389094455455
    tremor: 0.0719203930620404
    rate: 8.481244418153654
  label: back
  faults: []
- name: cube-insist-23
  object:
    shape: cube
    mass: 0.336363963361981
    friction: 1.4853272048971164
  grasp_force: 2.0948792929657065
  sensor_noise: 0.5842739998351765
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
    magnitude: 5.811467693938672
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.597022205064402
    tremor: 0.06961188670676464
    rate: 7.772440163743699
  label: back
  faults: []
- name: cube-approach-0
  object:
    shape: cube
    mass: 0.3982718760488629
    friction: 0.7001524301377241
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9159543781989506
    displacement:
    - 0.2763764849924326
    - -0.1446449283908662
    - -0.14670064385083548
    turn_deg:
    - 27.279306144753736
    - 7.176787871103507
    - -79.32161929732327
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.456472029384839
    onset: 1.8859173379609449
    duration: 1.6883478136156373
    rise: 0.3985518895148599
    off_axis_deg: 18.241218636099777
    tremor: 0.0737369188164382
  label: approach
  faults: []
- name: cube-approach-1
  object:
    shape: cube
    mass: 0.08770439920214745
    friction: 1.021487305674864
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.07333712098468
    displacement:
    - 0.026855043067182158
    - 0.3269626771453845
    - 0.1997215504416565
    turn_deg:
    - 2.523007050214338
    - 2.3579919763883814
    - -3.774855528257362
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.375669871895066
    onset: 2.4785830662052803
    duration: 1.9230059498150252
    rise: 0.5147420576249182
    off_axis_deg: 11.358558756395631
    tremor: 0.046897475055672246
  label: approach
  faults: []
- name: cube-approach-2
  object:
    shape: cube
    mass: 0.43085487464239364
    friction: 1.0805740922049165
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6085483187609387
    displacement:
    - 0.18308082231251896
    - 0.014678079512724653
    - -0.14535206343813523
    turn_deg:
    - 4.974896714059963
    - 25.052838546413412
    - 75.13539281519661
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5941350074873673
    onset: 1.4637707291474773
    duration: 1.5658462282438332
    rise: 0.7393409494740273
    off_axis_deg: 3.4844148677990527
    tremor: 0.05681446861953957
  label: approach
  faults: []
- name: cube-approach-3
  object:
    shape: cube
    mass: 0.05397900788815817
    friction: 1.1302319197318313
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9135477491534426
    displacement:
    - -0.06229232007846772
    - -0.34798241524001755
    - 0.38451618835905516
    turn_deg:
    - -11.369374632509984
    - -22.3728039768209
    - -37.117130701834654
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.215608227733919
    duration: 1.8930248376819976
    rise: 0.5326792021561519
    off_axis_deg: 10.334873514309958
    tremor: 0.0535188069168712
  label: approach
  faults: []
- name: cube-approach-4
  object:
    shape: cube
    mass: 0.2924882908295671
    friction: 1.1677094144422597
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1952714964107864
    displacement:
    - -0.06116478103331468
    - -0.224276751743261
    - 0.38111281695488053
    turn_deg:
    - 10.077896403210133
    - -21.851979132220144
    - -56.482355728806276
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.743275258881748
    onset: 2.6063079146835415
    duration: 1.3822302244404623
    rise: 0.30559732814517226
    off_axis_deg: 18.155975674754934
    tremor: 0.04226179960333557
  label: approach
  faults: []
- name: cube-approach-5
  object:
    shape: cube
    mass: 0.1856725013593289
    friction: 0.8151130442184619
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7688613444821497
    displacement:
    - -0.14217154645475738
    - -0.20090282078880367
    - -0.026556408899841764
    turn_deg:
    - 4.8064430247728485
    - -0.726064936831819
    - 2.3061586594133274
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.017044258328031
    onset: 1.950293492132897
    duration: 1.611785232245294
    rise: 0.21631666294454052
    off_axis_deg: 7.747250506738139
    tremor: 0.06162326950969395
  label: approach
  faults: []
- name: cube-approach-6
  object:
    shape: cube
    mass: 0.2959500027084616
    friction: 1.3566882644563898
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9713391106085524
    displacement:
    - 0.18521754266215928
    - -0.4598870738724862
    - -0.21033624160834963
    turn_deg:
    - -12.479068113565422
    - 15.702231451281898
    - 83.15925547971648
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9870847522312953
    onset: 2.3535667447832482
    duration: 2.1772419657522306
    rise: 0.7097281728692002
    off_axis_deg: 0.6957647706679038
    tremor: 0.07076508603858785
  label: approach
  faults: []
- name: cube-approach-7
  object:
    shape: cube
    mass: 0.29165500846777564
    friction: 0.94515884945695
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6857725238889493
    displacement:
    - -0.03276582010999727
    - -0.08091926612643158
    - 0.3020343004882204
    turn_deg:
    - 1.0783571743180862
    - -6.226539284255899
    - 41.216998537583606
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8389948892809702
    duration: 1.4990816303437668
    rise: 0.4598628770954716
    off_axis_deg: 16.304043901928654
    tremor: 0.007617210743596506
  label: approach
  faults: []
- name: cube-approach-8
  object:
    shape: cube
    mass: 0.41167324417357026
    friction: 1.4605167777846542
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6907528706439731
    displacement:
    - -0.19236064976242673
    - 0.03983761074779356
    - 0.15567201750551063
    turn_deg:
    - 3.9833931119635646
    - -28.38542510152748
    - -37.804243218001176
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9414607042527527
    onset: 1.7183230922440353
    duration: 1.6050382318955279
    rise: 0.7019979387205597
    off_axis_deg: 18.043945043895032
    tremor: 0.0213908584489543
  label: approach
  faults: []
- name: cube-approach-9
  object:
    shape: cube
    mass: 0.21231489175785145
    friction: 1.0159338752952154
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0480377352452868
    displacement:
    - -0.144592450172906
    - 0.027985514825734945
    - 0.40537904962350985
    turn_deg:
    - 14.596432567805204
    - 3.718056716105923
    - -75.67831335261327
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.857475866755422
    onset: 1.7194819915514656
    duration: 1.9462740006965331
    rise: 0.482059933759768
    off_axis_deg: 18.7095806962179
    tremor: 0.04782705204844619
  label: approach
  faults: []
- name: cube-approach-10
  object:
    shape: cube
    mass: 0.12490086564901551
    friction: 1.3303252991671348
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.5946779779535007
    displacement:
    - -0.177792266210867
    - -0.13893370701368854
    - 0.05400594112465572
    turn_deg:
    - -1.4018346446220635
    - -3.008654336140733
    - 43.321455933487044
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.06783610827987
    onset: 1.5815014709615451
    duration: 1.4137231698499404
    rise: 0.3673327389761437
    off_axis_deg: 17.472794840424907
    tremor: 0.017923017360466264
  label: approach
  faults: []
- name: cube-approach-11
  object:
    shape: cube
    mass: 0.4183827532579748
    friction: 0.9756650138039232
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.037303199941689
    displacement:
    - -0.22646304812955528
    - -0.4301204317476529
    - -0.17133343490843922
    turn_deg:
    - 16.735304490784007
    - -10.973373169116114
    - -67.36088162128686
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.5989799278794634
    duration: 1.1969401884510373
    rise: 0.2859277389753774
    off_axis_deg: 5.061049242421978
    tremor: 0.07140220667208805
  label: approach
  faults: []
- name: cube-approach-12
  object:
    shape: cube
    mass: 0.12329726114782949
    friction: 0.5733161740051635
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2896095670341208
    displacement:
    - -0.40378257259191414
    - -0.25415929721337865
    - -0.20856150879146057
    turn_deg:
    - 4.643499914720581
    - 6.050573260157049
    - -49.792890413881345
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5681560252988858
    onset: 2.1253360359222544
    duration: 1.2319543639073316
    rise: 0.20004063365177732
    off_axis_deg: 14.752923891148562
    tremor: 0.05056381015870924
  label: approach
  faults: []
- name: cube-approach-13
  object:
    shape: cube
    mass: 0.15231102988292333
    friction: 0.535669665618156
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7259301184400572
    displacement:
    - -0.0021566002290801744
    - 0.16278101189931596
    - 0.16813007698807594
    turn_deg:
    - 5.514537585752847
    - 16.659158347830765
    - -42.35619031457509
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.4922619729532085
    duration: 2.149400391072897
    rise: 0.666782160905707
    off_axis_deg: 17.888151430407213
    tremor: 0.030725726685972718
  label: approach
  faults: []
- name: cube-approach-14
  object:
    shape: cube
    mass: 0.0644868934815909
    friction: 1.0803415405126833
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8877108195362298
    displacement:
    - 0.061547774490623305
    - 0.2760769313063567
    - -0.10421449313632866
    turn_deg:
    - -6.187180747421712
    - 23.470338462696738
    - 43.66917141368327
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.5207013113874353
    duration: 1.3817990048134945
    rise: 0.20898154324485707
    off_axis_deg: 16.627209264914285
    tremor: 0.054233723777264535
  label: approach
  faults: []
- name: cube-approach-15
  object:
    shape: cube
    mass: 0.060993317618730045
    friction: 1.249899353523161
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.292557309430575
    displacement:
    - 0.1388349268269485
    - 0.16616929123336965
    - 0.5048732645522893
    turn_deg:
    - -18.85786705875639
    - -12.643420485412783
    - -16.100374824886103
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6188880418514726
    onset: 1.9927539013275335
    duration: 1.2246482518458977
    rise: 0.3545593777770744
    off_axis_deg: 6.186065055788827
    tremor: 0.009827078466174735
  label: approach
  faults: []
- name: cube-approach-16
  object:
    shape: cube
    mass: 0.09912767973718989
    friction: 1.34397464597378
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8034979191268626
    displacement:
    - 0.024427977353085967
    - -0.24075573177393572
    - 0.00904526874450094
    turn_deg:
    - -6.220918945879874
    - -15.822608154780625
    - -14.17538025668506
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.2067002642073574
    duration: 1.247981872785119
    rise: 0.24125529575117766
    off_axis_deg: 2.8620886120787747
    tremor: 0.009006250078440923
  label: approach
  faults: []
- name: cube-approach-17
  object:
    shape: cube
    mass: 0.12545870290567207
    friction: 1.3893628330878403
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1371681264784819
    displacement:
    - -0.027537624873411572
    - -0.05344197313820321
    - -0.5832499955681114
    turn_deg:
    - -23.238598655918782
    - 9.77469936423735
    - 19.906680288752142
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1965576958600015
    onset: 1.8053930813887895
    duration: 1.664328128523048
    rise: 0.7089401529750434
    off_axis_deg: 11.234182117864906
    tremor: 0.0783666464409479
  label: approach
  faults: []
- name: cube-approach-18
  object:
    shape: cube
    mass: 0.2432701886028149
    friction: 0.6309885837109697
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2211623258630322
    displacement:
    - 0.3934928084402544
    - -0.26803404147855303
    - 0.11053450416709991
    turn_deg:
    - 16.43623038493967
    - -24.407684591541724
    - 78.9900813355786
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.7995871718550478
    duration: 1.233373827574669
    rise: 0.21391513556002284
    off_axis_deg: 15.57260178139219
    tremor: 0.019619725858001404
  label: approach
  faults: []
- name: cube-approach-19
  object:
    shape: cube
    mass: 0.0618825251960616
    friction: 1.1502947849100287
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9523519547896272
    displacement:
    - -0.17256143286090833
    - -0.3263562100940019
    - -0.3100031970310487
    turn_deg:
    - -9.51565758701989
    - -17.46977848794914
    - 40.45074889019759
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1572189927914294
    onset: 2.2110878206659077
    duration: 1.595254326929694
    rise: 0.7508659154151229
    off_axis_deg: 13.551790906483799
    tremor: 0.06608459394551852
  label: approach
  faults: []
- name: cube-approach-20
  object:
    shape: cube
    mass: 0.4290611239479383
    friction: 1.1565211322862603
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7771926980115305
    displacement:
    - -0.06763069649821012
    - -0.22879131770400357
    - -0.06593220746511909
    turn_deg:
    - 4.46498239197755
    - -20.282447142009055
    - -50.07370355549083
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6831542491649367
    onset: 1.9835882036993409
    duration: 1.775079904722986
    rise: 0.3561009042994596
    off_axis_deg: 14.857543830228082
    tremor: 0.014362098256056485
  label: approach
  faults: []
- name: cube-approach-21
  object:
    shape: cube
    mass: 0.4724421550536262
    friction: 0.5912048335574187
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1786272523093888
    displacement:
    - -0.3805965996803338
    - -0.16328534558694782
    - 0.34797271168591254
    turn_deg:
    - 4.390870387974003
    - -27.567566306683002
    - -21.904043445666957
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.9050718919468164
    duration: 1.5307502472894698
    rise: 0.5581760680301012
    off_axis_deg: 10.708167209919157
    tremor: 0.0480416932908284
  label: approach
  faults: []
- name: cube-approach-22
  object:
    shape: cube
    mass: 0.22612422105437135
    friction: 0.8200722547647238
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7488736656975218
    displacement:
    - -0.029879699394907602
    - 0.17869779326586993
    - -0.2100759517630177
    turn_deg:
    - -2.0118061440927044
    - -3.3390274497564625
    - -27.93120889506899
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4902248246445966
    onset: 1.8382926005663789
    duration: 1.3300901956895406
    rise: 0.3010776592359888
    off_axis_deg: 9.420684263865455
    tremor: 0.03140301676195722
  label: approach
  faults: []
- name: cube-approach-23
  object:
    shape: cube
    mass: 0.2012873303824862
    friction: 0.7354678721975686
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7092334860756794
    displacement:
    - -0.0632498589386717
    - 0.16134331235535906
    - -0.2981649827032538
    turn_deg:
    - 22.155749041282565
    - -12.056626625833124
    - -27.99792003729167
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2839214798507324
    onset: 2.081735183438939
    duration: 1.2292247911970047
    rise: 0.2266317433911943
    off_axis_deg: 5.970102082070836
    tremor: 0.07351663119393247
  label: approach
  faults: []
- name: cube-sequence-front-up
  object:
    shape: cube
    mass: 0.0982533636995418
    friction: 0.9609605829682808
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
    magnitude: 4.414628169923462
    onset: 0.5
    duration: 1.7818526693371337
    rise: 0.5322198965934632
    off_axis_deg: 8.0886302190235
    tremor: 0.023568690181708662
  - kind: pull
    direction: up
    magnitude: 2.488612738216152
    onset: 3.0818526693371338
    duration: 1.875461891388702
    rise: 0.5748632838497685
    off_axis_deg: 12.566679723079162
    tremor: 0.06394939749769565
  - kind: pull
    direction: back
    magnitude: 2.0949555944454796
    onset: 5.757314560725836
    duration: 1.7392049594822567
    rise: 0.41911058699655906
    off_axis_deg: 11.524813241268268
    tremor: 0.05987926969342799
  label: sequence
  faults: []
- name: cube-sequence-front-down
  object:
    shape: cube
    mass: 0.469260068699455
    friction: 0.8480928746629258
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
    magnitude: 3.6950365293309004
    onset: 0.5
    duration: 1.4342366186321276
    rise: 0.5680799977764637
    off_axis_deg: 11.145791529173684
    tremor: 0.026115721612159977
  - kind: pull
    direction: down
    magnitude: 3.095285129298781
    onset: 2.734236618632128
    duration: 1.7066336840812197
    rise: 0.519900805253063
    off_axis_deg: 12.026511286794683
    tremor: 0.03867227030771859
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.240870302713348
    duration: 1.5873075336219076
    rise: 0.6002357837156885
    off_axis_deg: 8.307014766250711
    tremor: 0.03298575731370781
  label: sequence
  faults: []
- name: cube-sequence-front-twist
  object:
    shape: cube
    mass: 0.1569130477765754
    friction: 0.5432115297007158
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
    magnitude: 4.165379916621114
    onset: 0.5
    duration: 1.9338708520971402
    rise: 0.7473950798762123
    off_axis_deg: 16.802630372330476
    tremor: 0.026022848770379428
  - kind: torque
    axis: roll
    magnitude: 0.011768888274513603
    onset: 3.23387085209714
    duration: 1.0670676801410277
    rise: 0.3081582651791701
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.1009385322381675
    duration: 1.4497611489941429
    rise: 0.521966949453425
    off_axis_deg: 14.124272531199333
    tremor: 0.0026262731978779997
  label: sequence
  faults: []
- name: cube-sequence-front-bump
  object:
    shape: cube
    mass: 0.49372243985741604
    friction: 1.170925962344536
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
    magnitude: 4.9635454526839276
    onset: 0.5
    duration: 1.3806844860064398
    rise: 0.43034305506109294
    off_axis_deg: 6.334994115878187
    tremor: 0.01145609417597128
  - kind: impulse
    direction: back
    magnitude: 9.486977263367226
    onset: 2.68068448600644
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.1013437291078683
    onset: 3.50068448600644
    duration: 1.6000973636357099
    rise: 0.23546356062060333
    off_axis_deg: 17.821056291845775
    tremor: 0.01286393056569274
  label: sequence
  faults: []
- name: cube-sequence-up-front
  object:
    shape: cube
    mass: 0.13168936584388188
    friction: 1.345031871917828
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
    magnitude: 4.674804166156368
    onset: 0.5
    duration: 1.554407890766523
    rise: 0.22850097761659993
    off_axis_deg: 9.00000994119187
    tremor: 0.053855632949670586
  - kind: pull
    direction: front
    magnitude: 4.437650246083553
    onset: 2.854407890766523
    duration: 1.3482068240845833
    rise: 0.4338711321792988
    off_axis_deg: 7.649604734259087
    tremor: 0.04839290092079204
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.002614714851106
    duration: 1.7431025695370748
    rise: 0.6377562226278828
    off_axis_deg: 9.727078973595392
    tremor: 0.06378756487240911
  label: sequence
  faults: []
- name: cube-sequence-up-down
  object:
    shape: cube
    mass: 0.09912181255374825
    friction: 1.1795680450555373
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
    magnitude: 3.4463325785155505
    onset: 0.5
    duration: 1.387245497189646
    rise: 0.5215754968614477
    off_axis_deg: 18.195560782965106
    tremor: 0.029139435986980714
  - kind: pull
    direction: down
    magnitude: 4.80637423913119
    onset: 2.687245497189646
    duration: 1.6294297712159191
    rise: 0.460129416954362
    off_axis_deg: 8.127612812870932
    tremor: 0.0026921889721649795
  - kind: pull
    direction: back
    magnitude: 2.980934549512566
    onset: 5.116675268405564
    duration: 1.6851532589209206
    rise: 0.6403589774559482
    off_axis_deg: 5.513556240013983
    tremor: 0.009034375293077206
  label: sequence
  faults: []
- name: cube-sequence-up-twist
  object:
    shape: cube
    mass: 0.32343211392831184
    friction: 0.6494568346057659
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
    magnitude: 1.564569428271576
    onset: 0.5
    duration: 1.6224082496578769
    rise: 0.7911226436069267
    off_axis_deg: 0.8102956872926281
    tremor: 0.03272762926988811
  - kind: torque
    axis: pitch
    magnitude: 0.022068011160679444
    onset: 2.9224082496578765
    duration: 1.149864102157455
    rise: 0.2799878769048176
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.150211595607654
    onset: 4.872272351815331
    duration: 1.6520691164707257
    rise: 0.5560014775834607
    off_axis_deg: 16.78440270816882
    tremor: 0.026906706288695164
  label: sequence
  faults: []
- name: cube-sequence-up-bump
  object:
    shape: cube
    mass: 0.2147743712062961
    friction: 0.8187042668479931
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
    magnitude: 3.9250785471654495
    onset: 0.5
    duration: 1.5366577485294888
    rise: 0.5028247058618456
    off_axis_deg: 6.019080175222326
    tremor: 0.002780920383308452
  - kind: impulse
    direction: back
    magnitude: 5.797765058549024
    onset: 2.836657748529489
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.5320240166102135
    onset: 3.656657748529489
    duration: 1.9551978941898902
    rise: 0.6412741638001602
    off_axis_deg: 10.674377417572533
    tremor: 0.0760818179652256
  label: sequence
  faults: []
- name: cube-sequence-down-front
  object:
    shape: cube
    mass: 0.17767734455610978
    friction: 1.1411237491868693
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
    magnitude: 1.6689795228036526
    onset: 0.5
    duration: 1.792678446501433
    rise: 0.7305062390434012
    off_axis_deg: 19.692677396248683
    tremor: 0.07473613026493459
  - kind: pull
    direction: front
    magnitude: 2.7879372072297084
    onset: 3.0926784465014325
    duration: 1.842475328043061
    rise: 0.46153974075391047
    off_axis_deg: 7.746084427871544
    tremor: 0.001684415679359983
  - kind: pull
    direction: back
    magnitude: 4.844010629062394
    onset: 5.735153774544494
    duration: 1.7181457103996642
    rise: 0.31976759217243844
    off_axis_deg: 17.030226316219963
    tremor: 0.055226761693200066
  label: sequence
  faults: []
- name: cube-sequence-down-up
  object:
    shape: cube
    mass: 0.4862917858673157
    friction: 1.0864475478722913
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
    magnitude: 3.4443030555462752
    onset: 0.5
    duration: 1.775149630263751
    rise: 0.7740701831296779
    off_axis_deg: 6.731534306396876
    tremor: 0.02748057393129442
  - kind: pull
    direction: up
    magnitude: 1.0071089983438557
    onset: 3.075149630263751
    duration: 2.0809458861030534
    rise: 0.7463702205137062
    off_axis_deg: 9.26365407912034
    tremor: 0.024161306777257047
  - kind: pull
    direction: back
    magnitude: 4.7385548179938475
    onset: 5.956095516366804
    duration: 1.4038483970926994
    rise: 0.3154515358173922
    off_axis_deg: 19.921083268882313
    tremor: 0.03787821279988684
  label: sequence
  faults: []
- name: cube-sequence-down-twist
  object:
    shape: cube
    mass: 0.1956752006758788
    friction: 1.1897662153991058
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
    magnitude: 4.238815729747124
    onset: 0.5
    duration: 1.3943782582710251
    rise: 0.38096683726309855
    off_axis_deg: 16.811911801538322
    tremor: 0.05389951518514183
  - kind: torque
    axis: pitch
    magnitude: 0.022869811259280438
    onset: 2.6943782582710254
    duration: 1.071553022600987
    rise: 0.4234810996746806
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.565931280872013
    duration: 1.943107292452793
    rise: 0.7934901311265579
    off_axis_deg: 15.132758249146466
    tremor: 0.06127090041031317
  label: sequence
  faults: []
- name: cube-sequence-down-bump
  object:
    shape: cube
    mass: 0.47357207100916165
    friction: 1.1701050124802181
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
    magnitude: 3.0377820627868135
    onset: 0.5
    duration: 1.3617149906199146
    rise: 0.3540579096919613
    off_axis_deg: 13.90650879363676
    tremor: 0.021359160315075308
  - kind: impulse
    direction: up
    magnitude: 7.903153530489391
    onset: 2.661714990619915
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.3579259925783473
    onset: 3.481714990619915
    duration: 1.5508584830207033
    rise: 0.5762200928825281
    off_axis_deg: 17.298390671762782
    tremor: 0.06609023191844476
  label: sequence
  faults: []
- name: cube-sequence-twist-front
  object:
    shape: cube
    mass: 0.3915528458585161
    friction: 0.6301929970105737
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
    magnitude: 0.019770559030410154
    onset: 0.5
    duration: 1.2852036494347086
    rise: 0.2457499884608652
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.6387070561105994
    onset: 2.5852036494347086
    duration: 1.230289966509007
    rise: 0.27444538893883086
    off_axis_deg: 16.656765105906416
    tremor: 0.054568802864263966
  - kind: pull
    direction: back
    magnitude: 4.423997368714229
    onset: 4.615493615943715
    duration: 1.49676233704396
    rise: 0.5384504588738954
    off_axis_deg: 18.15709254758562
    tremor: 0.03465573056703158
  label: sequence
  faults: []
- name: cube-sequence-twist-up
  object:
    shape: cube
    mass: 0.4160039768948717
    friction: 0.6024227939820862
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
    magnitude: 0.03520364790905917
    onset: 0.5
    duration: 1.5717050225098212
    rise: 0.4519198644637469
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.8344095723705793
    onset: 2.871705022509821
    duration: 1.5297014493118557
    rise: 0.40098755059172597
    off_axis_deg: 18.08287113051906
    tremor: 0.03918134986520951
  - kind: pull
    direction: back
    magnitude: 4.866374557053751
    onset: 5.201406471821676
    duration: 1.530650862382109
    rise: 0.48003108226883456
    off_axis_deg: 13.455546806695303
    tremor: 0.07124609789433815
  label: sequence
  faults: []
- name: cube-sequence-twist-down
  object:
    shape: cube
    mass: 0.28791420467511486
    friction: 0.6465429611092612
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
    magnitude: 0.024886734526823127
    onset: 0.5
    duration: 1.2631267713142003
    rise: 0.20672261663996544
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.0006442843477092
    onset: 2.5631267713142005
    duration: 1.7550902430643842
    rise: 0.28460605519832466
    off_axis_deg: 8.846377738021067
    tremor: 0.05261603040100926
  - kind: pull
    direction: back
    magnitude: 2.860198094111996
    onset: 5.118217014378584
    duration: 2.131486999901969
    rise: 0.6460863037289399
    off_axis_deg: 14.971308260320752
    tremor: 0.06197085527675051
  label: sequence
  faults: []
- name: cube-sequence-twist-bump
  object:
    shape: cube
    mass: 0.10110449470922535
    friction: 1.3501684446203264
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
    magnitude: 0.014538559290580252
    onset: 0.5
    duration: 1.5968798202436765
    rise: 0.4985416852314143
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: up
    magnitude: 3.677130929787798
    onset: 2.8968798202436767
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.338428600334175
    onset: 3.716879820243677
    duration: 1.4359128134376038
    rise: 0.41043881462290505
    off_axis_deg: 12.037933060852337
    tremor: 0.07836983545758225
  label: sequence
  faults: []
- name: cube-sequence-bump-front
  object:
    shape: cube
    mass: 0.3395188737140291
    friction: 0.6245749947231105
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
    magnitude: 3.2568410167478903
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.3634050858698625
    onset: 1.32
    duration: 1.9032455197301292
    rise: 0.785756209003194
    off_axis_deg: 4.953139809752338
    tremor: 0.023247346430325628
  - kind: pull
    direction: back
    magnitude: 2.2614930675494516
    onset: 4.023245519730129
    duration: 1.6201755374618734
    rise: 0.7731182956737772
    off_axis_deg: 5.263579020715337
    tremor: 0.07501192926242821
  label: sequence
  faults: []
- name: cube-sequence-bump-up
  object:
    shape: cube
    mass: 0.15788210498048155
    friction: 0.8813592220171769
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
    magnitude: 9.537094510974246
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.5756107146717575
    onset: 1.32
    duration: 1.622174623930291
    rise: 0.41909998626057376
    off_axis_deg: 1.6368827837154787
    tremor: 0.048007594757963935
  - kind: pull
    direction: back
    magnitude: 4.546074032423478
    onset: 3.742174623930291
    duration: 1.507247280847177
    rise: 0.4759921560228981
    off_axis_deg: 13.969682056798318
    tremor: 0.03877344563063503
  label: sequence
  faults: []
- name: cube-sequence-bump-down
  object:
    shape: cube
    mass: 0.23586746080587395
    friction: 1.3869338967518292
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
    magnitude: 7.11254989088707
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 4.716528550789161
    onset: 1.32
    duration: 1.772542026479862
    rise: 0.6883427857653261
    off_axis_deg: 0.6138346555509977
    tremor: 0.040790774145103584
  - kind: pull
    direction: back
    magnitude: 4.01952948197682
    onset: 3.8925420264798616
    duration: 1.4454603231861705
    rise: 0.4753297574197082
    off_axis_deg: 12.16517114174119
    tremor: 0.07884513618744561
  label: sequence
  faults: []
- name: cube-sequence-bump-twist
  object:
    shape: cube
    mass: 0.29873324178818755
    friction: 1.0172431183746704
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
    magnitude: 4.2947123369297096
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: pitch
    magnitude: 0.015881578269074326
    onset: 1.32
    duration: 0.9050394798879657
    rise: 0.2017683581015334
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.0250394798879654
    duration: 1.284889635012834
    rise: 0.20324429349772155
    off_axis_deg: 12.892301039028416
    tremor: 0.062031964461086435
  label: sequence
  faults: []
- name: cylinder-back-0
  object:
    shape: cylinder
    mass: 0.1484084852269096
    friction: 0.729233353609274
  grasp_force: 1.8759791114354043
  sensor_noise: 1.3935892029997596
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
    magnitude: 1.9699190958860595
    onset: 0.5
    duration: 1.501110726623014
    rise: 0.5938350706462855
    off_axis_deg: 0.8965915787206624
    tremor: 0.07522996648449279
  label: back
  faults: []
- name: cylinder-back-1
  object:
    shape: cylinder
    mass: 0.1842873008848806
    friction: 1.2604931996815274
  grasp_force: 2.036308520122228
  sensor_noise: 0.8801835047220574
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
    magnitude: 1.8166246630896787
    onset: 0.5
    duration: 1.560892783027832
    rise: 0.7000387825537602
    off_axis_deg: 10.150739658986382
    tremor: 0.0617435641386053
  label: back
  faults: []
- name: cylinder-back-2
  object:
    shape: cylinder
    mass: 0.09145163659921896
    friction: 1.0331237609862665
  grasp_force: 1.8671774957602811
  sensor_noise: 1.7930649812501733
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
    magnitude: 1.6924538483858274
    onset: 0.5
    duration: 1.2473381701249653
    rise: 0.22580920468548832
    off_axis_deg: 10.351460702844648
    tremor: 0.04583465235537364
  label: back
  faults: []
- name: cylinder-back-3
  object:
    shape: cylinder
    mass: 0.3542523249035964
    friction: 0.5455673027684853
  grasp_force: 1.9598177327330033
  sensor_noise: 1.8906829608191416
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
    magnitude: 1.4133092828752174
    onset: 0.5
    duration: 1.754263855239985
    rise: 0.48548218771542967
    off_axis_deg: 8.727324228678565
    tremor: 0.06438657241254413
  label: back
  faults: []
- name: cylinder-back-4
  object:
    shape: cylinder
    mass: 0.10832844269305139
    friction: 1.4437991141315019
  grasp_force: 2.0520087372436664
  sensor_noise: 1.8582505134165603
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
    magnitude: 2.5291137391693117
    onset: 0.5
    duration: 1.5825892254407257
    rise: 0.38886731994664414
    off_axis_deg: 10.465000618287759
    tremor: 0.0460699268728133
  label: back
  faults: []
- name: cylinder-back-5
  object:
    shape: cylinder
    mass: 0.14792745323015305
    friction: 1.3068090723892198
  grasp_force: 1.7898438964834031
  sensor_noise: 1.8249360387507654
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
    magnitude: 4.592362563521787
    onset: 0.5
    duration: 1.7125044863923662
    rise: 0.44672935960154253
    off_axis_deg: 17.385483468962924
    tremor: 0.03753576575030052
  label: back
  faults: []
- name: cylinder-back-6
  object:
    shape: cylinder
    mass: 0.3896883257476269
    friction: 0.8157883508002637
  grasp_force: 1.8200397590489428
  sensor_noise: 1.9139385349076476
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
    magnitude: 2.3233741266783334
    onset: 0.5
    duration: 1.6376060275055957
    rise: 0.2731106575543963
    off_axis_deg: 12.76757479998457
    tremor: 0.023214619415141743
  label: back
  faults: []
- name: cylinder-back-7
  object:
    shape: cylinder
    mass: 0.46449208766376193
    friction: 1.1831247573273895
  grasp_force: 2.2580528076395265
  sensor_noise: 1.9191150952997968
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
    magnitude: 4.746876808544716
    onset: 0.5
    duration: 1.770055612997816
    rise: 0.43158037273524624
    off_axis_deg: 5.868319431481828
    tremor: 0.0481560369579631
  label: back
  faults: []
- name: cylinder-back-8
  object:
    shape: cylinder
    mass: 0.3457160978030167
    friction: 1.4107235244262977
  grasp_force: 2.1030037581649856
  sensor_noise: 1.121714786231136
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
    magnitude: 2.8426378521461504
    onset: 0.5
    duration: 1.9752101343056925
    rise: 0.6755002503002494
    off_axis_deg: 2.918795942501944
    tremor: 0.023194861708016382
  label: back
  faults: []
- name: cylinder-back-9
  object:
    shape: cylinder
    mass: 0.14714408166518173
    friction: 1.3145131142409827
  grasp_force: 2.2445305152201676
  sensor_noise: 0.620266035219891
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
    magnitude: 4.364696089642662
    onset: 0.5
    duration: 1.7692429932756455
    rise: 0.412871201886259
    off_axis_deg: 5.186691428000105
    tremor: 0.05387552552098815
  label: back
  faults: []
- name: cylinder-back-10
  object:
    shape: cylinder
    mass: 0.2901790800930899
    friction: 1.390525176390151
  grasp_force: 2.2319303540879845
  sensor_noise: 0.7785424884598388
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
    magnitude: 2.3358991922122265
    onset: 0.5
    duration: 1.5574423413543697
    rise: 0.6870679561608157
    off_axis_deg: 14.934258310989676
    tremor: 0.011922959343482331
  label: back
  faults: []
- name: cylinder-back-11
  object:
    shape: cylinder
    mass: 0.1610101306277484
    friction: 0.7964744248368248
  grasp_force: 2.2942686469128595
  sensor_noise: 1.9677803702545336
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
    magnitude: 1.4867836939774302
    onset: 0.5
    duration: 2.1441237498264085
    rise: 0.7635215581762711
    off_axis_deg: 15.115824078135578
    tremor: 0.03204142858209552
  label: back
  faults: []
- name: cylinder-back-12
  object:
    shape: cylinder
    mass: 0.12437127519931246
    friction: 1.0458602998715887
  grasp_force: 1.7519154904576597
  sensor_noise: 1.210012913869783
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
    magnitude: 4.883738641602862
    onset: 0.5
    duration: 1.8320119133184816
    rise: 0.7429821502611891
    off_axis_deg: 10.356067996247836
    tremor: 0.06126270537635395
  label: back
  faults: []
- name: cylinder-back-13
  object:
    shape: cylinder
    mass: 0.07434690190164489
    friction: 0.8249209645334954
  grasp_force: 1.9556710092197425
  sensor_noise: 1.7110058553862602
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
    magnitude: 3.989878716049191
    onset: 0.5
    duration: 1.5604214786161708
    rise: 0.5641182680046705
    off_axis_deg: 19.565827788755318
    tremor: 0.0639507347438465
  label: back
  faults: []
- name: cylinder-back-14
  object:
    shape: cylinder
    mass: 0.3319074755816768
    friction: 1.32404641526497
  grasp_force: 1.805017921711587
  sensor_noise: 1.7619111314877829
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
    magnitude: 3.6586866052159133
    onset: 0.5
    duration: 1.8395190784178883
    rise: 0.36436896590666235
    off_axis_deg: 12.683613002148494
    tremor: 0.011735850847171108
  label: back
  faults: []
- name: cylinder-back-15
  object:
    shape: cylinder
    mass: 0.40620561089140717
    friction: 1.0517402970389602
  grasp_force: 1.9668162867332621
  sensor_noise: 0.8961614260566205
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
    magnitude: 4.469745823727681
    onset: 0.5
    duration: 1.5186728401896472
    rise: 0.5887993060259402
    off_axis_deg: 9.507656835405388
    tremor: 0.07774812025062253
  label: back
  faults: []
- name: cylinder-back-16
  object:
    shape: cylinder
    mass: 0.2232262632591085
    friction: 1.1522559908479169
  grasp_force: 2.2630957140496935
  sensor_noise: 1.9679273416487666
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
    magnitude: 2.5704918689311724
    onset: 0.5
    duration: 1.9893468770199134
    rise: 0.6954765464044528
    off_axis_deg: 16.30423908329317
    tremor: 0.07657553882233317
  label: back
  faults: []
- name: cylinder-back-17
  object:
    shape: cylinder
    mass: 0.056788993200616006
    friction: 0.8667101259278861
  grasp_force: 2.0670784704668352
  sensor_noise: 1.9042032914390856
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
    magnitude: 4.951758738150699
    onset: 0.5
    duration: 1.5673003523233153
    rise: 0.7521129147819272
    off_axis_deg: 4.905328777722351
    tremor: 0.06720749287164758
  label: back
  faults: []
- name: cylinder-back-18
  object:
    shape: cylinder
    mass: 0.27539649343086814
    friction: 0.5810675458458009
  grasp_force: 1.9037956029351355
  sensor_noise: 0.5437960239469128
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
    magnitude: 3.5723596499272467
    onset: 0.5
    duration: 1.6993526365075744
    rise: 0.2759849976974572
    off_axis_deg: 6.580115101397914
    tremor: 0.02558407478312958
  label: back
  faults: []
- name: cylinder-back-19
  object:
    shape: cylinder
    mass: 0.38191889760767833
    friction: 1.4469650969089831
  grasp_force: 1.8819786783721195
  sensor_noise: 1.6733263639715632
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
    magnitude: 3.3411457684592225
    onset: 0.5
    duration: 1.7760016130668088
    rise: 0.34116013806891543
    off_axis_deg: 2.6600636126418586
    tremor: 0.027115899136137794
  label: back
  faults: []
- name: cylinder-back-20
  object:
    shape: cylinder
    mass: 0.24839779351273789
    friction: 1.0332321246951501
  grasp_force: 1.743011326792814
  sensor_noise: 0.84474393517597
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
    magnitude: 3.5643382916024513
    onset: 0.5
    duration: 1.5689635630998962
    rise: 0.29599624093595744
    off_axis_deg: 17.463493846999576
    tremor: 0.04235021748775823
  label: back
  faults: []
- name: cylinder-back-21
  object:
    shape: cylinder
    mass: 0.12804390528928733
    friction: 1.4987775531546799
  grasp_force: 1.8250512132895313
  sensor_noise: 0.8608596353087388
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
    magnitude: 1.6878406410205722
    onset: 0.5
    duration: 1.5402509227881847
    rise: 0.620388344704335
    off_axis_deg: 1.3645613163162773
    tremor: 0.07751963703601847
  label: back
  faults: []
- name: cylinder-back-22
  object:
    shape: cylinder
    mass: 0.06005334840140644
    friction: 1.2794632159978057
  grasp_force: 2.1821532723569046
  sensor_noise: 1.8091580024618927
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
    magnitude: 2.13892143216919
    onset: 0.5
    duration: 1.639301443473692
    rise: 0.4119173624658696
    off_axis_deg: 18.916944029454335
    tremor: 0.011439645077098
  label: back
  faults: []
- name: cylinder-back-23
  object:
    shape: cylinder
    mass: 0.39567260866085574
    friction: 1.164773959759012
  grasp_force: 2.1382658552718117
  sensor_noise: 1.9121456821693301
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
    magnitude: 4.66371389339053
    onset: 0.5
    duration: 1.4675685276546804
    rise: 0.5323115077137994
    off_axis_deg: 4.848326966803642
    tremor: 0.05263412952519806
  label: back
  faults: []
- name: cylinder-front-0
  object:
    shape: cylinder
    mass: 0.35348784629962443
    friction: 0.6785844901141227
  grasp_force: 2.2330069614644024
  sensor_noise: 0.9231677887455219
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
    magnitude: 4.503821021988639
    onset: 0.5
    duration: 1.5848740042261733
    rise: 0.6666371709131091
    off_axis_deg: 6.774543298348696
    tremor: 0.06380655136695274
  label: front
  faults: []
- name: cylinder-front-1
  object:
    shape: cylinder
    mass: 0.4275480519022683
    friction: 0.6370754018355286
  grasp_force: 1.7053317911624153
  sensor_noise: 1.9228560434211892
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
    magnitude: 4.029805068890551
    onset: 0.5
    duration: 1.8135595392871353
    rise: 0.5123966339262636
    off_axis_deg: 19.10116065065548
    tremor: 0.0012629710859369415
  label: front
  faults: []
- name: cylinder-front-2
  object:
    shape: cylinder
    mass: 0.2809665574061507
    friction: 1.4239089439757167
  grasp_force: 1.82781308165487
  sensor_noise: 0.7180686757265411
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
    magnitude: 2.3063115895337445
    onset: 0.5
    duration: 1.9791679148551253
    rise: 0.489639101095325
    off_axis_deg: 12.830007504969336
    tremor: 0.03065762661387437
  label: front
  faults: []
- name: cylinder-front-3
  object:
    shape: cylinder
    mass: 0.14491990792013695
    friction: 0.9807229233685496
  grasp_force: 2.1036772685283345
  sensor_noise: 0.6134448289305755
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
    magnitude: 1.2647490997022262
    onset: 0.5
    duration: 1.4568087399520246
    rise: 0.5485612538263613
    off_axis_deg: 0.015618725690194069
    tremor: 0.04506202636024101
  label: front
  faults: []
- name: cylinder-front-4
  object:
    shape: cylinder
    mass: 0.3465860673636324
    friction: 0.7584294099673727
  grasp_force: 2.047070836897229
  sensor_noise: 0.9511796288595089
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
    magnitude: 3.7842507456291
    onset: 0.5
    duration: 1.7749422399795085
    rise: 0.5308547882456943
    off_axis_deg: 17.53902793169681
    tremor: 0.027451455855747105
  label: front
  faults: []
- name: cylinder-front-5
  object:
    shape: cylinder
    mass: 0.10119087103642012
    friction: 1.3676198628274192
  grasp_force: 1.714779938619418
  sensor_noise: 1.9335747005460684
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
    magnitude: 1.0653694885734937
    onset: 0.5
    duration: 1.1682246192754469
    rise: 0.3420425227076801
    off_axis_deg: 12.136818510592187
    tremor: 0.06197994154222018
  label: front
  faults: []
- name: cylinder-front-6
  object:
    shape: cylinder
    mass: 0.4172958707251278
    friction: 0.9370670489318149
  grasp_force: 2.1517829943217435
  sensor_noise: 1.530842931043293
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
    magnitude: 3.046153298991028
    onset: 0.5
    duration: 1.7539249077963857
    rise: 0.40590480580364263
    off_axis_deg: 19.69071743475729
    tremor: 0.006333350292307438
  label: front
  faults: []
- name: cylinder-front-7
  object:
    shape: cylinder
    mass: 0.3541221212747826
    friction: 1.2956464680195752
  grasp_force: 1.7320557070177436
  sensor_noise: 1.1120176562777373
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
    magnitude: 3.5637521399772525
    onset: 0.5
    duration: 1.8082873432348323
    rise: 0.6575545703038463
    off_axis_deg: 19.7754031231702
    tremor: 0.06638592088635029
  label: front
  faults: []
- name: cylinder-front-8
  object:
    shape: cylinder
    mass: 0.27125584674497116
    friction: 1.0060965525409116
  grasp_force: 1.876238904793672
  sensor_noise: 1.6991233075230743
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
    magnitude: 4.856834866013843
    onset: 0.5
    duration: 2.1404776772868885
    rise: 0.6455194109717658
    off_axis_deg: 14.121720031310023
    tremor: 0.025491804338298785
  label: front
  faults: []
- name: cylinder-front-9
  object:
    shape: cylinder
    mass: 0.33989602766241644
    friction: 0.8262686958966241
  grasp_force: 2.1104240168424466
  sensor_noise: 1.2987421447658842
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
    magnitude: 4.601238259677782
    onset: 0.5
    duration: 1.7033522343461223
    rise: 0.6077326551082676
    off_axis_deg: 18.211077740448548
    tremor: 0.030897075524020823
  label: front
  faults: []
- name: cylinder-front-10
  object:
    shape: cylinder
    mass: 0.25585022772306465
    friction: 0.8148441730435502
  grasp_force: 1.86340101136749
  sensor_noise: 1.887640605709727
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
    magnitude: 1.1724793179912143
    onset: 0.5
    duration: 2.016948114737165
    rise: 0.5656446215965277
    off_axis_deg: 7.2966369109176465
    tremor: 0.03201072240912587
  label: front
  faults: []
- name: cylinder-front-11
  object:
    shape: cylinder
    mass: 0.1689652217743387
    friction: 0.5591489134901618
  grasp_force: 1.8239011194831787
  sensor_noise: 0.8839450870262167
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
    magnitude: 1.207620862292203
    onset: 0.5
    duration: 1.418933450582276
    rise: 0.3962955288429615
    off_axis_deg: 7.154645437827584
    tremor: 0.017487509473861573
  label: front
  faults: []
- name: cylinder-front-12
  object:
    shape: cylinder
    mass: 0.1732951383894157
    friction: 1.4482136078328942
  grasp_force: 1.7467989797146615
  sensor_noise: 0.949049039735057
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
    magnitude: 4.429410965682785
    onset: 0.5
    duration: 1.5193361953133895
    rise: 0.38688618236817107
    off_axis_deg: 0.975509645551782
    tremor: 0.05500453279692475
  label: front
  faults: []
- name: cylinder-front-13
  object:
    shape: cylinder
    mass: 0.0504537783074053
    friction: 0.6574106797837038
  grasp_force: 2.1046172564883983
  sensor_noise: 1.592632137364983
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
    magnitude: 4.956346551322968
    onset: 0.5
    duration: 2.1630749961920093
    rise: 0.7259925299734336
    off_axis_deg: 3.1290613488039876
    tremor: 0.05366223009317893
  label: front
  faults: []
- name: cylinder-front-14
  object:
    shape: cylinder
    mass: 0.12917466866288946
    friction: 1.4833701823497343
  grasp_force: 2.1477815332275436
  sensor_noise: 1.9600402201584786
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
    magnitude: 1.6873274949697663
    onset: 0.5
    duration: 1.8134635583401322
    rise: 0.5850241005207377
    off_axis_deg: 11.625282557819677
    tremor: 0.03447130782477707
  label: front
  faults: []
- name: cylinder-front-15
  object:
    shape: cylinder
    mass: 0.06867003868851546
    friction: 0.799843427946393
  grasp_force: 1.7109001825362609
  sensor_noise: 0.9091240994843519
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
    magnitude: 1.2302918603120538
    onset: 0.5
    duration: 1.7017894258586792
    rise: 0.6933023726269583
    off_axis_deg: 13.71762846640991
    tremor: 0.0077452998744534
  label: front
  faults: []
- name: cylinder-front-16
  object:
    shape: cylinder
    mass: 0.12925211179326976
    friction: 1.1476066438744237
  grasp_force: 1.714067773341309
  sensor_noise: 0.538040486403739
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
    magnitude: 4.462337962171452
    onset: 0.5
    duration: 1.4938109965805526
    rise: 0.34015260388729507
    off_axis_deg: 16.33094497667094
    tremor: 0.07603063752012845
  label: front
  faults: []
- name: cylinder-front-17
  object:
    shape: cylinder
    mass: 0.43098113228564944
    friction: 0.9322386399337056
  grasp_force: 2.0605073014093955
  sensor_noise: 0.917796537603464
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
    magnitude: 4.241342740284098
    onset: 0.5
    duration: 1.4641053869616873
    rise: 0.34605521174903564
    off_axis_deg: 6.460804981891526
    tremor: 0.07872605514691201
  label: front
  faults: []
- name: cylinder-front-18
  object:
    shape: cylinder
    mass: 0.08463480465288425
    friction: 1.1710381095618811
  grasp_force: 1.9087073787499589
  sensor_noise: 0.9126882750145209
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
    magnitude: 3.547204137980601
    onset: 0.5
    duration: 1.3849959970674788
    rise: 0.49698683447954317
    off_axis_deg: 0.9714366668517238
    tremor: 0.03560621184816253
  label: front
  faults: []
- name: cylinder-front-19
  object:
    shape: cylinder
    mass: 0.27620518413122314
    friction: 0.9203852366084853
  grasp_force: 2.1676635599651144
  sensor_noise: 1.872562944354804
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
    magnitude: 2.9216933002042347
    onset: 0.5
    duration: 1.5205360210291363
    rise: 0.4353584342073311
    off_axis_deg: 13.379263902168884
    tremor: 0.032649261495345895
  label: front
  faults: []
- name: cylinder-front-20
  object:
    shape: cylinder
    mass: 0.4181752111979454
    friction: 1.1267198644209024
  grasp_force: 1.9177499738408095
  sensor_noise: 0.7765746663104272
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
    magnitude: 3.784597387970099
    onset: 0.5
    duration: 2.160774662806265
    rise: 0.7445434105219635
    off_axis_deg: 12.554531684762393
    tremor: 0.06312129014353023
  label: front
  faults: []
- name: cylinder-front-21
  object:
    shape: cylinder
    mass: 0.1119053639120908
    friction: 0.9238364140233924
  grasp_force: 1.8201779842125003
  sensor_noise: 1.8077726410130053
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
    magnitude: 1.3574314834272636
    onset: 0.5
    duration: 1.2885354276905439
    rise: 0.2840836808196806
    off_axis_deg: 1.0595373866880142
    tremor: 0.07139817591288136
  label: front
  faults: []
- name: cylinder-front-22
  object:
    shape: cylinder
    mass: 0.46088685668473534
    friction: 1.4201942162023071
  grasp_force: 2.224219053592246
  sensor_noise: 1.957175842130329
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
    magnitude: 1.428936354178128
    onset: 0.5
    duration: 2.1144298356676616
    rise: 0.779439066528852
    off_axis_deg: 9.827157669526462
    tremor: 0.00522529967270164
  label: front
  faults: []
- name: cylinder-front-23
  object:
    shape: cylinder
    mass: 0.4278604003540104
    friction: 1.174907837848438
  grasp_force: 2.0137331019260687
  sensor_noise: 0.6693796842238017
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
    magnitude: 4.478162291593023
    onset: 0.5
    duration: 1.5000100542032457
    rise: 0.36930717677812136
    off_axis_deg: 2.6787559979965048
    tremor: 0.0099736162124053
  label: front
  faults: []
- name: cylinder-up-0
  object:
    shape: cylinder
    mass: 0.24875461159014245
    friction: 1.2510011239514036
  grasp_force: 1.716290529465057
  sensor_noise: 1.8620898500943683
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
    magnitude: 4.523245439791657
    onset: 0.5
    duration: 1.6633449796969977
    rise: 0.3845643612606503
    off_axis_deg: 13.713219056468622
    tremor: 0.019139778035005835
  label: up
  faults: []
- name: cylinder-up-1
  object:
    shape: cylinder
    mass: 0.4912313511395479
    friction: 0.6330608027449169
  grasp_force: 2.0334500157444424
  sensor_noise: 1.077114187429478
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
    magnitude: 2.0573261506466567
    onset: 0.5
    duration: 1.5612868291898794
    rise: 0.23634083986907983
    off_axis_deg: 18.153038087095528
    tremor: 0.0763348233749696
  label: up
  faults: []
- name: cylinder-up-2
  object:
    shape: cylinder
    mass: 0.22005270069242766
    friction: 0.7138793472083748
  grasp_force: 2.0052926195712932
  sensor_noise: 0.6399479479664545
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
    magnitude: 3.277942308341227
    onset: 0.5
    duration: 1.3010840985705516
    rise: 0.2740366438794103
    off_axis_deg: 10.082971074883593
    tremor: 0.005402170138073288
  label: up
  faults: []
- name: cylinder-up-3
  object:
    shape: cylinder
    mass: 0.4249998070702888
    friction: 0.939046601153781
  grasp_force: 2.1768494829711793
  sensor_noise: 1.337189193671372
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
    magnitude: 4.9426741629183235
    onset: 0.5
    duration: 2.08666108129725
    rise: 0.6410496639486531
    off_axis_deg: 13.279159014748316
    tremor: 0.07952009779694763
  label: up
  faults: []
- name: cylinder-up-4
  object:
    shape: cylinder
    mass: 0.08896767682755724
    friction: 0.686699080398608
  grasp_force: 2.208994583793938
  sensor_noise: 1.7619697734941675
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
    magnitude: 1.4650839690102262
    onset: 0.5
    duration: 1.345836848030427
    rise: 0.4895543366826867
    off_axis_deg: 7.1010989507191935
    tremor: 0.004298467769459648
  label: up
  faults: []
- name: cylinder-up-5
  object:
    shape: cylinder
    mass: 0.47208176377601563
    friction: 1.136651745405259
  grasp_force: 2.2270596409517815
  sensor_noise: 1.1983953934176432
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
    magnitude: 1.8014017401175422
    onset: 0.5
    duration: 2.077537431514206
    rise: 0.6042354306746345
    off_axis_deg: 0.8048975450182616
    tremor: 0.07532034750065385
  label: up
  faults: []
- name: cylinder-up-6
  object:
    shape: cylinder
    mass: 0.3389096878563417
    friction: 0.8207435518147669
  grasp_force: 1.7367898014528707
  sensor_noise: 1.7681298493092141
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
    magnitude: 3.728435760360461
    onset: 0.5
    duration: 1.593101570349275
    rise: 0.5074428018038206
    off_axis_deg: 3.114210513791431
    tremor: 0.041097329546956135
  label: up
  faults: []
- name: cylinder-up-7
  object:
    shape: cylinder
    mass: 0.3889877375990634
    friction: 1.0302608489211915
  grasp_force: 1.908497842427889
  sensor_noise: 1.4774647875024052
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
    magnitude: 1.2242373642409503
    onset: 0.5
    duration: 1.8814508468785114
    rise: 0.6066911220535207
    off_axis_deg: 2.7477865499686915
    tremor: 0.005330111186486146
  label: up
  faults: []
- name: cylinder-up-8
  object:
    shape: cylinder
    mass: 0.2821816435824942
    friction: 0.6008487484659819
  grasp_force: 1.78252711092455
  sensor_noise: 1.271086832099018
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
    magnitude: 3.305855900713016
    onset: 0.5
    duration: 1.457514792976028
    rise: 0.6152429257003176
    off_axis_deg: 17.46726317162729
    tremor: 0.076736929573943
  label: up
  faults: []
- name: cylinder-up-9
  object:
    shape: cylinder
    mass: 0.14636801275934852
    friction: 0.6738199617643024
  grasp_force: 1.9793825741609425
  sensor_noise: 0.8149357599049702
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
    magnitude: 2.793036672774989
    onset: 0.5
    duration: 1.7361233778157747
    rise: 0.38635137649893836
    off_axis_deg: 15.261016250874968
    tremor: 0.048190819722709034
  label: up
  faults: []
- name: cylinder-up-10
  object:
    shape: cylinder
    mass: 0.4551576545845349
    friction: 0.974316777330219
  grasp_force: 2.191314228701859
  sensor_noise: 0.6333136609841402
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
    magnitude: 1.4880958400089743
    onset: 0.5
    duration: 1.6038931185409993
    rise: 0.7522095898733161
    off_axis_deg: 19.64462153728358
    tremor: 0.07588675020442158
  label: up
  faults: []
- name: cylinder-up-11
  object:
    shape: cylinder
    mass: 0.2714289319266092
    friction: 0.7636006871777635
  grasp_force: 2.0841810394287332
  sensor_noise: 0.6188259349987751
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
    magnitude: 2.8805974674495647
    onset: 0.5
    duration: 1.341243209625111
    rise: 0.3185599864130825
    off_axis_deg: 19.197340006407202
    tremor: 0.05440601359502655
  label: up
  faults: []
- name: cylinder-up-12
  object:
    shape: cylinder
    mass: 0.07946699263514129
    friction: 1.4970074993045985
  grasp_force: 2.2072044373751565
  sensor_noise: 1.634320426586449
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
    magnitude: 4.466817897425604
    onset: 0.5
    duration: 1.2506916581345466
    rise: 0.3567864129911851
    off_axis_deg: 11.143119969451256
    tremor: 0.05143004236451389
  label: up
  faults: []
- name: cylinder-up-13
  object:
    shape: cylinder
    mass: 0.14370892343643632
    friction: 1.0376855814839616
  grasp_force: 1.8779565612931957
  sensor_noise: 0.7445166654517832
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
    magnitude: 4.058942470713536
    onset: 0.5
    duration: 1.067350821726464
    rise: 0.21742173167346565
    off_axis_deg: 2.8334952184048756
    tremor: 0.04264636615138576
  label: up
  faults: []
- name: cylinder-up-14
  object:
    shape: cylinder
    mass: 0.28565424133781764
    friction: 0.9373558912975768
  grasp_force: 1.9821493535455892
  sensor_noise: 1.9261743418530042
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
    magnitude: 4.818684578737868
    onset: 0.5
    duration: 1.6691115463341502
    rise: 0.5823625134036001
    off_axis_deg: 11.874704247144114
    tremor: 0.024237414906855444
  label: up
  faults: []
- name: cylinder-up-15
  object:
    shape: cylinder
    mass: 0.4179086401953118
    friction: 0.9928453410378768
  grasp_force: 2.0154138081869473
  sensor_noise: 0.8129839812336694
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
    magnitude: 2.7815516120823722
    onset: 0.5
    duration: 1.5962905730409256
    rise: 0.4080360076031996
    off_axis_deg: 4.501053950194816
    tremor: 0.029512141977945668
  label: up
  faults: []
- name: cylinder-up-16
  object:
    shape: cylinder
    mass: 0.3413262996648057
    friction: 0.930455466919254
  grasp_force: 1.8940806400705572
  sensor_noise: 1.9535691931564774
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
    magnitude: 1.8370451912124564
    onset: 0.5
    duration: 1.7281766089382373
    rise: 0.42708817350132916
    off_axis_deg: 7.924379815529119
    tremor: 0.054724173008681855
  label: up
  faults: []
- name: cylinder-up-17
  object:
    shape: cylinder
    mass: 0.2816110036358533
    friction: 0.5907408238198384
  grasp_force: 1.9846413558898013
  sensor_noise: 1.69527437751214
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
    magnitude: 2.7836419129795926
    onset: 0.5
    duration: 1.9851698527884825
    rise: 0.7045770791739829
    off_axis_deg: 11.27185372194777
    tremor: 0.01680514240336379
  label: up
  faults: []
- name: cylinder-up-18
  object:
    shape: cylinder
    mass: 0.45605241783050343
    friction: 1.4522910267939353
  grasp_force: 1.9571218278306894
  sensor_noise: 1.4108225437454522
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
    magnitude: 3.0923951645802092
    onset: 0.5
    duration: 1.6842589961096
    rise: 0.5724821759127908
    off_axis_deg: 0.5542890507884812
    tremor: 0.04301825783635832
  label: up
  faults: []
- name: cylinder-up-19
  object:
    shape: cylinder
    mass: 0.45878256232293874
    friction: 0.7550642510662953
  grasp_force: 1.8991343664259088
  sensor_noise: 1.4737880214961563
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
    magnitude: 3.249643736152107
    onset: 0.5
    duration: 1.9183568553552028
    rise: 0.7100070285424884
    off_axis_deg: 15.671162089278392
    tremor: 0.06897742841396898
  label: up
  faults: []
- name: cylinder-up-20
  object:
    shape: cylinder
    mass: 0.3665559839865887
    friction: 1.3469147027866726
  grasp_force: 1.9815348063671139
  sensor_noise: 1.6754280502202046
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
    magnitude: 1.9485954634417926
    onset: 0.5
    duration: 1.1548760958330162
    rise: 0.21060275328840897
    off_axis_deg: 4.242427012770278
    tremor: 0.07129168449565106
  label: up
  faults: []
- name: cylinder-up-21
  object:
    shape: cylinder
    mass: 0.07162215117746222
    friction: 1.3132592630493938
  grasp_force: 2.232207666023688
  sensor_noise: 0.7900589955022466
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
    magnitude: 4.663825386667426
    onset: 0.5
    duration: 2.1830451195052962
    rise: 0.7238728677508985
    off_axis_deg: 2.125692304403788
    tremor: 0.025030980126901935
  label: up
  faults: []
- name: cylinder-up-22
  object:
    shape: cylinder
    mass: 0.05582312756513708
    friction: 0.5370859741422094
  grasp_force: 1.9184583011380663
  sensor_noise: 0.6727398704679755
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
    magnitude: 4.450760481893481
    onset: 0.5
    duration: 1.4649783059664805
    rise: 0.3429907540136166
    off_axis_deg: 11.62068987270972
    tremor: 0.06410461977276447
  label: up
  faults: []
- name: cylinder-up-23
  object:
    shape: cylinder
    mass: 0.16007955503220794
    friction: 1.4484445162432529
  grasp_force: 1.9318682596356043
  sensor_noise: 1.1103584759445702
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
    magnitude: 1.544116013280549
    onset: 0.5
    duration: 1.5209690574293968
    rise: 0.31163245208376084
    off_axis_deg: 10.594136632761712
    tremor: 0.014621156883911066
  label: up
  faults: []
- name: cylinder-down-0
  object:
    shape: cylinder
    mass: 0.1186679175257376
    friction: 0.8563657280979289
  grasp_force: 2.143279804986426
  sensor_noise: 1.4966467998043171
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
    magnitude: 2.4605842172968986
    onset: 0.5
    duration: 1.5072464049319088
    rise: 0.6307148066348229
    off_axis_deg: 6.630728989469132
    tremor: 0.034819734401868856
  label: down
  faults: []
- name: cylinder-down-1
  object:
    shape: cylinder
    mass: 0.32064694561859786
    friction: 0.9352126299857101
  grasp_force: 1.7444474204235365
  sensor_noise: 1.5891616791163956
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
    magnitude: 1.0525355318982754
    onset: 0.5
    duration: 1.5070332224720882
    rise: 0.7067250789813697
    off_axis_deg: 3.178011531244107
    tremor: 0.07863602777384263
  label: down
  faults: []
- name: cylinder-down-2
  object:
    shape: cylinder
    mass: 0.12249083145114736
    friction: 1.0134335332447328
  grasp_force: 2.277432984839069
  sensor_noise: 1.8123731840216526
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
    magnitude: 1.3574868061939735
    onset: 0.5
    duration: 2.163896037528098
    rise: 0.6755850741785648
    off_axis_deg: 11.292455905214725
    tremor: 0.01240185058747568
  label: down
  faults: []
- name: cylinder-down-3
  object:
    shape: cylinder
    mass: 0.2497001084267888
    friction: 0.7196746071175775
  grasp_force: 1.8393785050269376
  sensor_noise: 1.7890753368291588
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
    magnitude: 1.4212016280299178
    onset: 0.5
    duration: 1.7356717729272897
    rise: 0.25670733201053064
    off_axis_deg: 19.54051510497142
    tremor: 0.06835300979274304
  label: down
  faults: []
- name: cylinder-down-4
  object:
    shape: cylinder
    mass: 0.4467177937154005
    friction: 0.9965163628351571
  grasp_force: 2.036666303645438
  sensor_noise: 1.4255598845535389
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
    magnitude: 3.1851514202449684
    onset: 0.5
    duration: 1.8290713609284233
    rise: 0.49468791405170104
    off_axis_deg: 18.40143883888659
    tremor: 0.07140993328974878
  label: down
  faults: []
- name: cylinder-down-5
  object:
    shape: cylinder
    mass: 0.06524666347661297
    friction: 0.9019882781508407
  grasp_force: 1.7644750362958461
  sensor_noise: 1.9582747628098076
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
    magnitude: 3.5371623533507215
    onset: 0.5
    duration: 1.4197557797208957
    rise: 0.4914794417111634
    off_axis_deg: 9.204263193810169
    tremor: 0.07684106207546187
  label: down
  faults: []
- name: cylinder-down-6
  object:
    shape: cylinder
    mass: 0.2575761725784103
    friction: 0.8672555844868186
  grasp_force: 1.9339579383947958
  sensor_noise: 0.6724680575299238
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
    magnitude: 4.525787190063205
    onset: 0.5
    duration: 1.362810142614198
    rise: 0.43829195923895137
    off_axis_deg: 14.857670070700523
    tremor: 0.004945331691163188
  label: down
  faults: []
- name: cylinder-down-7
  object:
    shape: cylinder
    mass: 0.08856053768832989
    friction: 1.1290560983063593
  grasp_force: 2.26000542438424
  sensor_noise: 1.342217178359508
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
    magnitude: 2.749464053166644
    onset: 0.5
    duration: 1.613215330515159
    rise: 0.4373575363648742
    off_axis_deg: 8.637609704930455
    tremor: 0.010231602389134507
  label: down
  faults: []
- name: cylinder-down-8
  object:
    shape: cylinder
    mass: 0.4698955391894601
    friction: 0.9780100599212689
  grasp_force: 1.7479237209076917
  sensor_noise: 1.7062008604437673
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
    magnitude: 1.29163083871553
    onset: 0.5
    duration: 1.4670098477147209
    rise: 0.6284283756936595
    off_axis_deg: 13.71651805149176
    tremor: 0.06011752818998398
  label: down
  faults: []
- name: cylinder-down-9
  object:
    shape: cylinder
    mass: 0.4432541122326101
    friction: 0.9526929320539156
  grasp_force: 1.901637950042389
  sensor_noise: 1.5684414929210997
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
    magnitude: 1.3927418494397723
    onset: 0.5
    duration: 1.6276262700481032
    rise: 0.6247466706834701
    off_axis_deg: 9.604246711069393
    tremor: 0.013358129711430272
  label: down
  faults: []
- name: cylinder-down-10
  object:
    shape: cylinder
    mass: 0.06594569942066843
    friction: 1.4897509196733312
  grasp_force: 1.9573505678344014
  sensor_noise: 1.0557698665146096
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
    magnitude: 1.7957439568270845
    onset: 0.5
    duration: 1.6086181496767489
    rise: 0.24048258920671484
    off_axis_deg: 11.026514544768986
    tremor: 0.06877370008947344
  label: down
  faults: []
- name: cylinder-down-11
  object:
    shape: cylinder
    mass: 0.4236639714355887
    friction: 1.2950982152011576
  grasp_force: 2.149153269928803
  sensor_noise: 0.7999566925013493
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
    magnitude: 1.5597349928961117
    onset: 0.5
    duration: 1.6840809724295318
    rise: 0.6158446593178604
    off_axis_deg: 16.22267991592963
    tremor: 0.07302368114910544
  label: down
  faults: []
- name: cylinder-down-12
  object:
    shape: cylinder
    mass: 0.43784915441134203
    friction: 0.7164199344732568
  grasp_force: 2.016566573076789
  sensor_noise: 0.9265429445822131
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
    magnitude: 3.2934511538518554
    onset: 0.5
    duration: 1.4230795507515643
    rise: 0.2642151667211939
    off_axis_deg: 14.972915443879701
    tremor: 0.010372821475548619
  label: down
  faults: []
- name: cylinder-down-13
  object:
    shape: cylinder
    mass: 0.2211169896919004
    friction: 0.6382034558990249
  grasp_force: 1.8787828155947868
  sensor_noise: 1.5799970814449105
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
    magnitude: 1.1436126507516144
    onset: 0.5
    duration: 1.6241571286725676
    rise: 0.6045463472135402
    off_axis_deg: 9.325070937931168
    tremor: 0.04412001637197757
  label: down
  faults: []
- name: cylinder-down-14
  object:
    shape: cylinder
    mass: 0.47240441612441375
    friction: 0.8617903633147032
  grasp_force: 2.0653757645813147
  sensor_noise: 1.2893993620015103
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
    magnitude: 1.3161318899359542
    onset: 0.5
    duration: 1.837267455951354
    rise: 0.6117629793990476
    off_axis_deg: 19.86527189269563
    tremor: 0.07579693938398159
  label: down
  faults: []
- name: cylinder-down-15
  object:
    shape: cylinder
    mass: 0.31298608020989865
    friction: 0.5514119740170617
  grasp_force: 2.087033244160383
  sensor_noise: 0.9549948019106432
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
    magnitude: 3.0755836777283636
    onset: 0.5
    duration: 1.9360166229607547
    rise: 0.7961021320168935
    off_axis_deg: 18.43113890798332
    tremor: 0.03243478505359681
  label: down
  faults: []
- name: cylinder-down-16
  object:
    shape: cylinder
    mass: 0.4717837247736784
    friction: 0.9234639787848056
  grasp_force: 1.7974194566786281
  sensor_noise: 0.8255420648246026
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
    magnitude: 3.476435558344898
    onset: 0.5
    duration: 1.7871755684185375
    rise: 0.7557742677291597
    off_axis_deg: 4.38653324390438
    tremor: 0.0029351661466438996
  label: down
  faults: []
- name: cylinder-down-17
  object:
    shape: cylinder
    mass: 0.2964896973702329
    friction: 0.6544840468971177
  grasp_force: 2.03981171817232
  sensor_noise: 1.7472265935115945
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
    magnitude: 3.4189642509623024
    onset: 0.5
    duration: 1.5543855983421033
    rise: 0.6757009146350617
    off_axis_deg: 5.169285888602033
    tremor: 0.07299376972269588
  label: down
  faults: []
- name: cylinder-down-18
  object:
    shape: cylinder
    mass: 0.16922948594848233
    friction: 1.3717163959781469
  grasp_force: 2.2086030473667186
  sensor_noise: 1.0441507598567847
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
    magnitude: 3.0510245654651715
    onset: 0.5
    duration: 1.7093513802410516
    rise: 0.217903228043937
    off_axis_deg: 0.4065255692177794
    tremor: 0.052220517993051246
  label: down
  faults: []
- name: cylinder-down-19
  object:
    shape: cylinder
    mass: 0.315848769532387
    friction: 0.7107355038978393
  grasp_force: 2.112731164864538
  sensor_noise: 0.633997837311713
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
    magnitude: 4.1933003440169525
    onset: 0.5
    duration: 1.2620345966508473
    rise: 0.3098861008991596
    off_axis_deg: 0.5015846326939277
    tremor: 0.03256678542299957
  label: down
  faults: []
- name: cylinder-down-20
  object:
    shape: cylinder
    mass: 0.4268383102782946
    friction: 1.4316299799719934
  grasp_force: 2.2764880326343135
  sensor_noise: 0.9960513585818296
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
    magnitude: 2.3944495301621056
    onset: 0.5
    duration: 1.1816860371374232
    rise: 0.2801247144187589
    off_axis_deg: 0.9130908419615413
    tremor: 0.008749418844545387
  label: down
  faults: []
- name: cylinder-down-21
  object:
    shape: cylinder
    mass: 0.3203593430501911
    friction: 0.799836582941639
  grasp_force: 1.7684545632134003
  sensor_noise: 1.274969022532816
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
    magnitude: 4.517399977789513
    onset: 0.5
    duration: 1.3952803112145715
    rise: 0.5792875439831525
    off_axis_deg: 2.1142674355141478
    tremor: 0.03806607371122354
  label: down
  faults: []
- name: cylinder-down-22
  object:
    shape: cylinder
    mass: 0.44947228954658175
    friction: 0.7868263541439288
  grasp_force: 1.733479346531118
  sensor_noise: 0.9831474596870491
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
    magnitude: 2.423910122851611
    onset: 0.5
    duration: 2.1394644859361933
    rise: 0.6748679891867003
    off_axis_deg: 10.938039412364692
    tremor: 0.029952844709626003
  label: down
  faults: []
- name: cylinder-down-23
  object:
    shape: cylinder
    mass: 0.096996415906825
    friction: 1.0311899675798073
  grasp_force: 1.7384196372985181
  sensor_noise: 1.2667502464958318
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
    magnitude: 2.636525134619909
    onset: 0.5
    duration: 1.3955069758827596
    rise: 0.22409277232800506
    off_axis_deg: 1.3774090212293943
    tremor: 0.06882382386023214
  label: down
  faults: []
- name: cylinder-joint_grasp-0
  object:
    shape: cylinder
    mass: 0.15221820507733855
    friction: 1.4239002882642953
  grasp_force: 1.7146291482317575
  sensor_noise: 1.8216639590656578
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3271561212086199
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05103408346628294
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-1
  object:
    shape: cylinder
    mass: 0.16353136765130682
    friction: 1.2684259325001235
  grasp_force: 1.7739208374686348
  sensor_noise: 0.642564101959463
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.18174864758080653
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06042011157471637
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-2
  object:
    shape: cylinder
    mass: 0.10699345818002265
    friction: 1.2794003915439767
  grasp_force: 2.1812024909676553
  sensor_noise: 1.6042669656650486
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3825786464374378
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02589914272578822
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-3
  object:
    shape: cylinder
    mass: 0.07722475639515596
    friction: 1.0744322289892136
  grasp_force: 2.190282300160451
  sensor_noise: 1.378035111973817
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1762050847260663
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03215287423464723
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-4
  object:
    shape: cylinder
    mass: 0.07909797456382377
    friction: 0.9381832456234228
  grasp_force: 2.1032840798723194
  sensor_noise: 1.3044115373986107
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1683881467713857
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.046999422381496646
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-5
  object:
    shape: cylinder
    mass: 0.427515392039945
    friction: 1.1096999671332575
  grasp_force: 1.7937285698094465
  sensor_noise: 0.7504276461659867
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.40792860013345467
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.061905921023755514
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-6
  object:
    shape: cylinder
    mass: 0.08344854832818122
    friction: 1.3959126915105675
  grasp_force: 2.249929094526821
  sensor_noise: 1.4464436494918833
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.11558652032002575
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08114994572809098
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-7
  object:
    shape: cylinder
    mass: 0.1135072823053925
    friction: 0.9398037225635771
  grasp_force: 1.9744894927978742
  sensor_noise: 1.7455675450134427
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24683458912677547
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02661103692625546
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-8
  object:
    shape: cylinder
    mass: 0.15209195440332035
    friction: 0.7285753687636497
  grasp_force: 2.1331746749103653
  sensor_noise: 0.6748697104848677
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4130720390678432
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06427553134834069
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-9
  object:
    shape: cylinder
    mass: 0.21260687767999115
    friction: 0.5292196749792616
  grasp_force: 1.854850375612693
  sensor_noise: 1.927612497393824
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.48347647672037974
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04147723740550663
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-10
  object:
    shape: cylinder
    mass: 0.41314871278164267
    friction: 1.3856485473721079
  grasp_force: 2.294197032027697
  sensor_noise: 1.9958625392187774
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.31455994208589855
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03366492315795676
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-11
  object:
    shape: cylinder
    mass: 0.4505509693812185
    friction: 1.2206035482120974
  grasp_force: 1.9604684260779266
  sensor_noise: 0.95458137760485
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2917128341824117
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07818814857252744
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-12
  object:
    shape: cylinder
    mass: 0.28667478692781984
    friction: 1.2884939647786289
  grasp_force: 1.7041834496116535
  sensor_noise: 1.6941142672058969
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19273056885127243
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07541017271177747
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-13
  object:
    shape: cylinder
    mass: 0.3175082413834198
    friction: 0.748322842816715
  grasp_force: 2.171989985180223
  sensor_noise: 1.437761150626156
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3929036143489931
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06058282625126396
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-14
  object:
    shape: cylinder
    mass: 0.09436909657118131
    friction: 1.1530127062524516
  grasp_force: 2.1610149747275647
  sensor_noise: 1.7415312967654666
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.44426051799440236
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.060018762263102696
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-15
  object:
    shape: cylinder
    mass: 0.4601923668528626
    friction: 0.7166343282747355
  grasp_force: 1.7668962262624577
  sensor_noise: 1.6245119970562882
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4073700201042312
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09529778489905323
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-16
  object:
    shape: cylinder
    mass: 0.3728842701165206
    friction: 1.2946067011126905
  grasp_force: 1.9947296448836753
  sensor_noise: 0.8042819779663117
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.16807069452119944
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09547595341230972
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-17
  object:
    shape: cylinder
    mass: 0.19720199535855143
    friction: 0.5089414142695021
  grasp_force: 2.121174796937741
  sensor_noise: 1.152102002505464
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.46534524708512115
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07307392457443772
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-18
  object:
    shape: cylinder
    mass: 0.42334412134744454
    friction: 0.5962094475898458
  grasp_force: 1.949470250886593
  sensor_noise: 1.4814850844354888
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.33293392257925436
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.055226028453917164
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-19
  object:
    shape: cylinder
    mass: 0.3998879722744605
    friction: 1.2085125237882783
  grasp_force: 1.9078504323776948
  sensor_noise: 0.6227183975851587
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4495922133078608
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03903729249561428
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-20
  object:
    shape: cylinder
    mass: 0.44249446986179725
    friction: 0.8971033796527744
  grasp_force: 2.1370479863101153
  sensor_noise: 1.651255402417941
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.224990256266401
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03677173332233762
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-21
  object:
    shape: cylinder
    mass: 0.4082270918826083
    friction: 0.7468361043132475
  grasp_force: 2.265306037148033
  sensor_noise: 1.0875956709013974
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4087587948445093
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06816727939939031
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-22
  object:
    shape: cylinder
    mass: 0.3362082232519489
    friction: 1.118909325187368
  grasp_force: 2.197690209783322
  sensor_noise: 0.799375254460509
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28539430746562006
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06301864704557217
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-23
  object:
    shape: cylinder
    mass: 0.2665792907598627
    friction: 1.0754727201591423
  grasp_force: 1.8255253515015064
  sensor_noise: 1.363890928776723
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.288679363212369
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.035063211560503
  label: joint_grasp
  faults: []
- name: cylinder-twist-0
  object:
    shape: cylinder
    mass: 0.317808461090937
    friction: 0.6552749241537067
  grasp_force: 1.7897841107847865
  sensor_noise: 1.3208000098188495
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
    magnitude: 0.03618048346553302
    onset: 0.5
    duration: 1.3213782467324275
    rise: 0.24653880176577508
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-1
  object:
    shape: cylinder
    mass: 0.13742985953582554
    friction: 1.46817203530706
  grasp_force: 1.919365032126492
  sensor_noise: 1.7282877725337276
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
    magnitude: 0.03904544584516691
    onset: 0.5
    duration: 1.5775029895711423
    rise: 0.4130626091722611
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-2
  object:
    shape: cylinder
    mass: 0.4917395673478881
    friction: 0.6189993363023583
  grasp_force: 1.7064548110799151
  sensor_noise: 1.1042605800968934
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
    magnitude: 0.011239910709258859
    onset: 0.5
    duration: 1.5010311146359094
    rise: 0.545897275032276
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-3
  object:
    shape: cylinder
    mass: 0.16160771008712244
    friction: 1.1772288039724728
  grasp_force: 1.8611740198895999
  sensor_noise: 1.421477622748235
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
    magnitude: 0.01892024017699956
    onset: 0.5
    duration: 1.5865586356735606
    rise: 0.4697796151094274
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-4
  object:
    shape: cylinder
    mass: 0.21838327072115382
    friction: 1.075409793088691
  grasp_force: 2.2704072437753635
  sensor_noise: 0.642454864734662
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
    magnitude: 0.03448120552289131
    onset: 0.5
    duration: 1.5709395730940785
    rise: 0.5822205490662233
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-5
  object:
    shape: cylinder
    mass: 0.3737370288003461
    friction: 0.661795086768503
  grasp_force: 1.9081329179567665
  sensor_noise: 1.9267899689648418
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
    magnitude: 0.031133680825410764
    onset: 0.5
    duration: 1.2321578967747258
    rise: 0.43219187174063695
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-6
  object:
    shape: cylinder
    mass: 0.3596745366867296
    friction: 0.6826487397590877
  grasp_force: 2.041484687438342
  sensor_noise: 0.6648802579814745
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
    magnitude: 0.024340440036847787
    onset: 0.5
    duration: 1.2998267081734005
    rise: 0.23162603733499432
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-7
  object:
    shape: cylinder
    mass: 0.3503333365914201
    friction: 1.2272967245063384
  grasp_force: 1.9017214735485604
  sensor_noise: 0.5382057196999991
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
    magnitude: 0.02903820583696729
    onset: 0.5
    duration: 1.3452066847371347
    rise: 0.3392497643673912
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-8
  object:
    shape: cylinder
    mass: 0.13137415977648975
    friction: 1.4586295131189142
  grasp_force: 2.0004933979572552
  sensor_noise: 1.1498416376158511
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
    magnitude: 0.03901388652124503
    onset: 0.5
    duration: 1.1558763626248216
    rise: 0.37065434307833245
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-9
  object:
    shape: cylinder
    mass: 0.4680649787161499
    friction: 1.0398528819701798
  grasp_force: 2.0760821950559096
  sensor_noise: 0.7483646625398677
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
    magnitude: 0.0362897240176156
    onset: 0.5
    duration: 1.2060578607518724
    rise: 0.2752501663869562
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-10
  object:
    shape: cylinder
    mass: 0.23558908438930476
    friction: 0.9355000474726518
  grasp_force: 2.2779318095461347
  sensor_noise: 0.7154479224679772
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
    magnitude: 0.03118041509508667
    onset: 0.5
    duration: 1.7786977943279945
    rise: 0.5968372444953625
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-11
  object:
    shape: cylinder
    mass: 0.05041964489737795
    friction: 0.7424764024882804
  grasp_force: 2.220284264267504
  sensor_noise: 1.8473046908632909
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
    magnitude: 0.0179356719567414
    onset: 0.5
    duration: 1.0944144586252138
    rise: 0.2398451853656615
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-12
  object:
    shape: cylinder
    mass: 0.46061125012493365
    friction: 1.2779624343557843
  grasp_force: 2.250735499878288
  sensor_noise: 1.1289082112415882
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
    magnitude: 0.0165018001809327
    onset: 0.5
    duration: 1.4088071301553242
    rise: 0.389113839049209
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-13
  object:
    shape: cylinder
    mass: 0.10320286029503883
    friction: 0.9924879421736242
  grasp_force: 2.0140374184801635
  sensor_noise: 1.3801454116451477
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
    magnitude: 0.01924523418753178
    onset: 0.5
    duration: 1.4775307703157883
    rise: 0.3639036145056883
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-14
  object:
    shape: cylinder
    mass: 0.47554820933949565
    friction: 0.849495507947692
  grasp_force: 2.176401693857117
  sensor_noise: 0.610468126324274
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
    magnitude: 0.02103521492360914
    onset: 0.5
    duration: 1.3341003633639599
    rise: 0.5919048582981223
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-15
  object:
    shape: cylinder
    mass: 0.4450733516170801
    friction: 1.3120073524731355
  grasp_force: 1.860514270225194
  sensor_noise: 0.5825107327684759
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
    magnitude: 0.018558600559028075
    onset: 0.5
    duration: 1.5827291029729442
    rise: 0.5388099172414871
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-16
  object:
    shape: cylinder
    mass: 0.30333117869303877
    friction: 1.1305757505541973
  grasp_force: 2.1811281219958527
  sensor_noise: 1.5641449552903937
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
    magnitude: 0.010212221561243049
    onset: 0.5
    duration: 1.3353249811793062
    rise: 0.24307143373542361
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-17
  object:
    shape: cylinder
    mass: 0.29794457168870153
    friction: 1.0544587767156672
  grasp_force: 2.119351205896722
  sensor_noise: 0.7443317810341924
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
    magnitude: 0.037720659873180934
    onset: 0.5
    duration: 1.2143799183000783
    rise: 0.3360036823772739
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-18
  object:
    shape: cylinder
    mass: 0.297065757134455
    friction: 1.1178321175675145
  grasp_force: 2.2275507839272075
  sensor_noise: 0.7201620755515518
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
    magnitude: 0.02916902580852817
    onset: 0.5
    duration: 1.556197330816211
    rise: 0.5110654198439628
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-19
  object:
    shape: cylinder
    mass: 0.15296833403811014
    friction: 1.4324110744114504
  grasp_force: 1.9359929418950743
  sensor_noise: 1.7400389536131096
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
    magnitude: 0.037234616082968984
    onset: 0.5
    duration: 1.434595121886694
    rise: 0.40527432756475223
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-20
  object:
    shape: cylinder
    mass: 0.21620102243903694
    friction: 1.12761789668772
  grasp_force: 2.2800552944244994
  sensor_noise: 0.8956327634689026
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
    magnitude: 0.013247181947387299
    onset: 0.5
    duration: 1.589780271163276
    rise: 0.42331203214859847
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-21
  object:
    shape: cylinder
    mass: 0.3173522020301962
    friction: 0.8502736112786047
  grasp_force: 1.9230663061448947
  sensor_noise: 0.7057149603951542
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
    magnitude: 0.01626547475516939
    onset: 0.5
    duration: 0.9772703233817167
    rise: 0.258433135020817
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-22
  object:
    shape: cylinder
    mass: 0.10711831741926867
    friction: 1.4012523785839108
  grasp_force: 2.024402771518921
  sensor_noise: 1.035922386652317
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
    magnitude: 0.019280035958136415
    onset: 0.5
    duration: 0.9346850085386544
    rise: 0.22310250751327831
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-23
  object:
    shape: cylinder
    mass: 0.27739706802215985
    friction: 0.62157135935174
  grasp_force: 2.265091858886732
  sensor_noise: 0.5070276360004555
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
    magnitude: 0.013800847341972735
    onset: 0.5
    duration: 1.1851946216645914
    rise: 0.2649302118219946
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-bump-0
  object:
    shape: cylinder
    mass: 0.38634686423711456
    friction: 1.3522229529196
  grasp_force: 1.8400398362880872
  sensor_noise: 1.6553887893227073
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
    magnitude: 4.999412631439558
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
    mass: 0.06565466791276364
    friction: 1.3671314086432043
  grasp_force: 1.7027296959796754
  sensor_noise: 0.6683940015811511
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
    magnitude: 8.757801131171686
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
    mass: 0.31134294891310416
    friction: 0.9523806128733552
  grasp_force: 2.2625654017712993
  sensor_noise: 0.5721151114112834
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
    magnitude: 5.3806666974120345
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
    mass: 0.260954568826167
    friction: 0.5887521487454743
  grasp_force: 2.2435726008853236
  sensor_noise: 1.065381517083479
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
    magnitude: 6.174816275081242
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
    mass: 0.24287565618623053
    friction: 0.8329923997111921
  grasp_force: 2.2667561478509652
  sensor_noise: 1.6559858478867275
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
    magnitude: 5.538321190954723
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
    mass: 0.18481907921581497
    friction: 1.3908098313667114
  grasp_force: 2.2944591429863626
  sensor_noise: 1.0697040128703195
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
    magnitude: 4.497192179539061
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
    mass: 0.17516184735846324
    friction: 0.8114457838067894
  grasp_force: 1.877723370124191
  sensor_noise: 1.3735096841242393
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
    magnitude: 9.45513832858704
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
    mass: 0.14884653949614468
    friction: 0.9592227791865869
  grasp_force: 2.0652801230321423
  sensor_noise: 1.7970652681539192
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
    magnitude: 3.984365157076511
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
    mass: 0.22498787358922517
    friction: 1.325965048594278
  grasp_force: 2.065602505567849
  sensor_noise: 1.4801513378438718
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
    magnitude: 8.81028712504241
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
    mass: 0.4689057762623317
    friction: 1.0465391546907106
  grasp_force: 2.2024923126064584
  sensor_noise: 1.3414708664869237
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
    magnitude: 8.818029545349212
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
    mass: 0.4272226810919182
    friction: 0.7949798925644783
  grasp_force: 1.8845999243114577
  sensor_noise: 0.7692428397320271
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
    magnitude: 5.028462393223388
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
    mass: 0.4882192662487037
    friction: 0.9267843773446703
  grasp_force: 2.1498906893403866
  sensor_noise: 1.3454486818705633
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
    magnitude: 6.228928475783215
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
    mass: 0.3974694096285703
    friction: 1.1162109948626064
  grasp_force: 2.0346205455768076
  sensor_noise: 1.1765272582675963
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
    magnitude: 8.764946271619934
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
    mass: 0.3012521696129819
    friction: 0.5372182802667264
  grasp_force: 2.2921261286676566
  sensor_noise: 0.5942461600136613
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
    magnitude: 9.910187385731628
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
    mass: 0.33846165127653705
    friction: 0.6120577854894794
  grasp_force: 2.1599932436108795
  sensor_noise: 1.4171214973915447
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
    magnitude: 4.725811753175686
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
    mass: 0.20923123359996887
    friction: 0.6844741864842784
  grasp_force: 2.090141821724602
  sensor_noise: 1.8909640470767557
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
    magnitude: 5.5704549678459765
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-16
  object:
    shape: cylinder
    mass: 0.23430856214422757
    friction: 0.9947498869787538
  grasp_force: 1.755427275780037
  sensor_noise: 1.521879399425968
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
    magnitude: 6.853468079555986
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-17
  object:
    shape: cylinder
    mass: 0.050929692579270526
    friction: 0.9432314632139538
  grasp_force: 1.9078787146352179
  sensor_noise: 1.4249923215469982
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
    magnitude: 4.517052424539042
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-18
  object:
    shape: cylinder
    mass: 0.05960849520520319
    friction: 1.3778624611665904
  grasp_force: 1.8596175220807325
  sensor_noise: 1.1419174925071705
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
    magnitude: 3.342812253203414
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-19
  object:
    shape: cylinder
    mass: 0.3208639764032916
    friction: 0.9631637917712423
  grasp_force: 1.9485382067278862
  sensor_noise: 0.6574749462441503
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
    magnitude: 5.69890459808591
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-20
  object:
    shape: cylinder
    mass: 0.11073550084090492
    friction: 0.9279028836075589
  grasp_force: 2.0648993087283274
  sensor_noise: 0.5857860933377022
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
    magnitude: 8.091334797533165
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-21
  object:
    shape: cylinder
    mass: 0.42788215668170937
    friction: 0.930489739904407
  grasp_force: 2.1577273592850905
  sensor_noise: 1.769914398614632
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
    magnitude: 4.923529703400428
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-22
  object:
    shape: cylinder
    mass: 0.4651959307057557
    friction: 1.1235992035788194
  grasp_force: 2.0728881609493452
  sensor_noise: 1.9310043554605656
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
    magnitude: 9.805266969737445
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-23
  object:
    shape: cylinder
    mass: 0.2934092936260375
    friction: 1.1175675683632076
  grasp_force: 2.190430977623822
  sensor_noise: 1.223598314697028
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
    magnitude: 5.102663630341635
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
    mass: 0.12050770837165412
    friction: 0.7307724286562961
  grasp_force: 2.291127373230926
  sensor_noise: 1.6511319454584237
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
    magnitude: 7.817377132279806
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.84556681573481
    tremor: 0.06801431493831828
    rate: 6.756256701119154
  label: back
  faults: []
- name: cylinder-insist-1
  object:
    shape: cylinder
    mass: 0.41004517417635383
    friction: 1.0363666101333593
  grasp_force: 1.789243014347051
  sensor_noise: 1.9738398470427214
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
    magnitude: 5.552888312857705
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.828264204901629
    tremor: 0.06423216970018931
    rate: 3.101759572084031
  label: back
  faults: []
- name: cylinder-insist-2
  object:
    shape: cylinder
    mass: 0.1840455386126394
    friction: 0.5440927028699558
  grasp_force: 1.9197873262598855
  sensor_noise: 1.2130855629702193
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
    magnitude: 5.668123697863729
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.8401006495625705
    tremor: 0.002777735590205328
    rate: 4.336031881431554
  label: back
  faults: []
- name: cylinder-insist-3
  object:
    shape: cylinder
    mass: 0.09895794217641202
    friction: 1.413460589277563
  grasp_force: 1.8793436917810211
  sensor_noise: 0.9507682097476268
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
    magnitude: 5.5109874017579745
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.29598841408823
    tremor: 0.049667073847439264
    rate: 4.285003202083625
  label: back
  faults: []
- name: cylinder-insist-4
  object:
    shape: cylinder
    mass: 0.3805377908957234
    friction: 0.9838915250516277
  grasp_force: 1.869836971800691
  sensor_noise: 0.9685000030334202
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
    magnitude: 4.529175590516209
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.884344017841148
    tremor: 0.06967913198438709
    rate: 3.4541654911698156
  label: back
  faults: []
- name: cylinder-insist-5
  object:
    shape: cylinder
    mass: 0.2581216453302888
    friction: 1.0338109729899712
  grasp_force: 1.9742350253765704
  sensor_noise: 0.774910346526763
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
    magnitude: 7.26590985590489
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.169986335295515
    tremor: 0.00312327652924127
    rate: 7.520587674815001
  label: back
  faults: []
- name: cylinder-insist-6
  object:
    shape: cylinder
    mass: 0.3021637919543872
    friction: 1.478228280537726
  grasp_force: 2.2942839037247156
  sensor_noise: 1.6209446167351813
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
    magnitude: 4.106056751801919
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.373921314873673
    tremor: 0.07018858553055124
    rate: 4.867808098283311
  label: back
  faults: []
- name: cylinder-insist-7
  object:
    shape: cylinder
    mass: 0.27379813134848313
    friction: 0.6807466553999548
  grasp_force: 2.134144903868929
  sensor_noise: 1.8792788927333732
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
    magnitude: 6.003090539648828
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.6833564021303924
    tremor: 0.0490019527070714
    rate: 5.605139701551817
  label: back
  faults: []
- name: cylinder-insist-8
  object:
    shape: cylinder
    mass: 0.4653168366430123
    friction: 1.1914393393307758
  grasp_force: 1.8783429709252868
  sensor_noise: 0.5565388008314006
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
    magnitude: 6.16696070429134
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.021701962033559
    tremor: 0.01622284920619359
    rate: 5.813136935466571
  label: back
  faults: []
- name: cylinder-insist-9
  object:
    shape: cylinder
    mass: 0.3894777106600495
    friction: 0.5963183093074635
  grasp_force: 2.0852832217819297
  sensor_noise: 1.9419328384740668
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
    magnitude: 4.34238716422186
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.927210075246956
    tremor: 0.0030820292995010147
    rate: 9.201881956304582
  label: back
  faults: []
- name: cylinder-insist-10
  object:
    shape: cylinder
    mass: 0.370410999568349
    friction: 0.6679448906623646
  grasp_force: 2.2564222219440744
  sensor_noise: 1.9833537593323318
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
    magnitude: 5.044011522710222
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.8727463158368
    tremor: 0.07446857515560047
    rate: 9.644560083460547
  label: back
  faults: []
- name: cylinder-insist-11
  object:
    shape: cylinder
    mass: 0.39149900141707145
    friction: 0.5840127714076986
  grasp_force: 1.8254393383007994
  sensor_noise: 0.8019783206632879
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
    magnitude: 6.940679071807109
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.429245697469357
    tremor: 0.07033931238962109
    rate: 2.938630121715951
  label: back
  faults: []
- name: cylinder-insist-12
  object:
    shape: cylinder
    mass: 0.25091054320278067
    friction: 1.425045420582308
  grasp_force: 1.8881204292307245
  sensor_noise: 0.6664161275018283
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
    magnitude: 7.440446541041082
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.681418852213373
    tremor: 0.03244896638826002
    rate: 4.379003413412717
  label: back
  faults: []
- name: cylinder-insist-13
  object:
    shape: cylinder
    mass: 0.29660956436170616
    friction: 1.4639086809643729
  grasp_force: 1.8627425665287234
  sensor_noise: 1.1809769775151109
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
    magnitude: 7.979937247592067
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.383446098136318
    tremor: 0.006176446761136498
    rate: 6.5938478801956695
  label: back
  faults: []
- name: cylinder-insist-14
  object:
    shape: cylinder
    mass: 0.2980657251303786
    friction: 0.708947678698725
  grasp_force: 1.9054574785022231
  sensor_noise: 0.7630632017734444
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
    magnitude: 7.6846657590933525
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.449818318135584
    tremor: 0.03840984478229673
    rate: 9.852085163243457
  label: back
  faults: []
- name: cylinder-insist-15
  object:
    shape: cylinder
    mass: 0.4134914388106831
    friction: 1.4981352126791914
  grasp_force: 2.2500758291784964
  sensor_noise: 1.5469885022913774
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
    magnitude: 7.663017982966235
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.406670153675005
    tremor: 0.05309659213271823
    rate: 4.7549829365609595
  label: back
  faults: []
- name: cylinder-insist-16
  object:
    shape: cylinder
    mass: 0.16364622448102845
    friction: 0.9216857914884141
  grasp_force: 1.8263030051991949
  sensor_noise: 0.943288762343265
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
    magnitude: 7.249285861466775
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.99118558846451
    tremor: 0.0484092110032466
    rate: 6.4424320351076885
  label: back
  faults: []
- name: cylinder-insist-17
  object:
    shape: cylinder
    mass: 0.1726387609937753
    friction: 0.503699696230274
  grasp_force: 2.0712002840573644
  sensor_noise: 1.8576421284401412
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
    magnitude: 4.212752612306165
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.49159427148508517
    tremor: 0.03215499739476098
    rate: 9.40806939880747
  label: back
  faults: []
- name: cylinder-insist-18
  object:
    shape: cylinder
    mass: 0.34929124658881855
    friction: 1.4763436985416973
  grasp_force: 1.9640459470595424
  sensor_noise: 1.9711363412643657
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
    magnitude: 4.418965342971585
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.8107191472116702
    tremor: 0.022557431408583958
    rate: 4.917148684379919
  label: back
  faults: []
- name: cylinder-insist-19
  object:
    shape: cylinder
    mass: 0.3604993985324324
    friction: 0.8992173008097857
  grasp_force: 1.7638001517836084
  sensor_noise: 1.6741121308934013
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
    magnitude: 5.1532318047632195
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.793346489448497
    tremor: 0.023600942082794257
    rate: 4.7354463105393965
  label: back
  faults: []
- name: cylinder-insist-20
  object:
    shape: cylinder
    mass: 0.20710026424401107
    friction: 1.424022387169404
  grasp_force: 2.178826227779393
  sensor_noise: 0.6766270977319735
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
    magnitude: 7.923664412238944
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.475441957273164
    tremor: 0.021024853623603547
    rate: 9.969733167334955
  label: back
  faults: []
- name: cylinder-insist-21
  object:
    shape: cylinder
    mass: 0.3511219413548094
    friction: 0.9155795795597181
  grasp_force: 2.0650444374967285
  sensor_noise: 0.7268095648429111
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
    magnitude: 4.84822879923364
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.452148969276335
    tremor: 0.009081552004544404
    rate: 4.021661473564322
  label: back
  faults: []
- name: cylinder-insist-22
  object:
    shape: cylinder
    mass: 0.41971687691459075
    friction: 0.7992844507244415
  grasp_force: 2.1442034346635426
  sensor_noise: 0.5067845881647552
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
    magnitude: 5.709823286399987
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.482459331960495
    tremor: 0.04801287866892592
    rate: 7.278157035951661
  label: back
  faults: []
- name: cylinder-insist-23
  object:
    shape: cylinder
    mass: 0.2231570487526625
    friction: 1.1464013491936682
  grasp_force: 2.090513158160876
  sensor_noise: 1.878885530566431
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
    magnitude: 6.2100008451022255
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.431997372867935
    tremor: 0.03266861319269469
    rate: 4.701042862283011
  label: back
  faults: []
- name: cylinder-approach-0
  object:
    shape: cylinder
    mass: 0.2993594721204063
    friction: 0.5479577765403839
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7353111895984082
    displacement:
    - 0.2595615092703663
    - -0.08971002829329837
    - 0.0014373719017669966
    turn_deg:
    - 1.760293803096007
    - -22.79545246040031
    - 23.862349937947684
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.869573949041225
    duration: 1.400978680612913
    rise: 0.22267399434710544
    off_axis_deg: 7.74275876225744
    tremor: 0.002400491486287777
  label: approach
  faults: []
- name: cylinder-approach-1
  object:
    shape: cylinder
    mass: 0.13181031831813628
    friction: 0.6360246755114485
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7926912094029273
    displacement:
    - -0.07857017984911281
    - 0.06299882927299696
    - -0.24318543569588147
    turn_deg:
    - -0.20141353781664656
    - 1.2713507839239742
    - 54.264972055710444
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6295069824429378
    duration: 1.5807941877368212
    rise: 0.36818597781731477
    off_axis_deg: 18.519976661193652
    tremor: 0.038042931903148676
  label: approach
  faults: []
- name: cylinder-approach-2
  object:
    shape: cylinder
    mass: 0.21415382148311402
    friction: 0.6012646965937799
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1631128277485896
    displacement:
    - -0.48080063050201177
    - -0.009214348358644325
    - 0.2860316129259889
    turn_deg:
    - 17.877221024050456
    - -21.279903377916696
    - -78.05049729459297
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.2532536954232825
    onset: 2.1242135211474977
    duration: 1.6697305621951175
    rise: 0.5777189201764106
    off_axis_deg: 0.8788777333787157
    tremor: 0.004802695218322626
  label: approach
  faults: []
- name: cylinder-approach-3
  object:
    shape: cylinder
    mass: 0.20643730907201752
    friction: 1.398112082076706
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.150204672421005
    displacement:
    - 0.37172584681640547
    - 0.23778658962542257
    - 0.26377046625075024
    turn_deg:
    - -17.82390032391643
    - 20.12665890560323
    - -79.31156088382139
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6452016393840165
    onset: 2.425182466234154
    duration: 1.5787997631180044
    rise: 0.6442916992954586
    off_axis_deg: 4.8491505329425255
    tremor: 0.07817133114104771
  label: approach
  faults: []
- name: cylinder-approach-4
  object:
    shape: cylinder
    mass: 0.45253194145930625
    friction: 1.4986257123874127
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8279792859503492
    displacement:
    - -0.08482312367456459
    - -0.17589580043405612
    - 0.09813510950987323
    turn_deg:
    - 3.5551998396321753
    - 28.871840535204758
    - 46.66813047339963
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.4853113110684415
    onset: 1.7778930057372933
    duration: 1.341178628324971
    rise: 0.4802315266821484
    off_axis_deg: 10.125771563484262
    tremor: 0.005054756155857083
  label: approach
  faults: []
- name: cylinder-approach-5
  object:
    shape: cylinder
    mass: 0.15238570669613521
    friction: 0.731076410509126
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7088879180286274
    displacement:
    - 0.09901868161628932
    - -0.0813415085486662
    - 0.20929700740044568
    turn_deg:
    - -26.156623793995706
    - -9.262370292933774
    - 38.754659055082584
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5770208296129096
    onset: 1.6801948770710755
    duration: 1.6521627877294416
    rise: 0.530347505750455
    off_axis_deg: 14.26828724799186
    tremor: 0.04921731454677668
  label: approach
  faults: []
- name: cylinder-approach-6
  object:
    shape: cylinder
    mass: 0.2948741459724429
    friction: 0.7529142579512079
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.3051016764016579
    displacement:
    - -0.1893402699574053
    - 0.1817775554585389
    - -0.47186959121258093
    turn_deg:
    - 5.222825771920688
    - 6.1177566735362605
    - -22.256470519452563
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3027277376608035
    onset: 2.6046422737657084
    duration: 1.7555357248213763
    rise: 0.38218578072286336
    off_axis_deg: 16.328633282509575
    tremor: 0.05395542072344009
  label: approach
  faults: []
- name: cylinder-approach-7
  object:
    shape: cylinder
    mass: 0.36915161096978627
    friction: 0.6094327637118357
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9839212995465403
    displacement:
    - -0.2928186352029456
    - 0.15864190044189408
    - -0.31470216508312376
    turn_deg:
    - 0.0008704348876077708
    - -0.006249553768179756
    - 68.57300050148496
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.85952602175683
    onset: 2.106132636612406
    duration: 1.5299350508111214
    rise: 0.49749095489274947
    off_axis_deg: 8.035562729736194
    tremor: 0.06696091900292155
  label: approach
  faults: []
- name: cylinder-approach-8
  object:
    shape: cylinder
    mass: 0.17883030460747834
    friction: 1.4952107163757444
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.961104646163176
    displacement:
    - 0.04566150172546949
    - 0.2704265490482486
    - -0.21897135411686874
    turn_deg:
    - 3.1772888741250442
    - -24.921917844795214
    - 85.27857492471568
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.1461347731500164
    duration: 1.7412629834409787
    rise: 0.42295080426925225
    off_axis_deg: 15.084114913362344
    tremor: 0.06180798105331964
  label: approach
  faults: []
- name: cylinder-approach-9
  object:
    shape: cylinder
    mass: 0.4469039341818588
    friction: 1.1313277808611766
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1233758321173704
    displacement:
    - 0.15993155804812323
    - 0.346337777186295
    - -0.4136141321469966
    turn_deg:
    - -3.5821161195764115
    - -5.751244704183532
    - 48.86104986168215
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0835391687868676
    onset: 2.0397498742220965
    duration: 1.5369898767944372
    rise: 0.6588826774709231
    off_axis_deg: 6.90272575604808
    tremor: 0.016563790153269
  label: approach
  faults: []
- name: cylinder-approach-10
  object:
    shape: cylinder
    mass: 0.09533415943642809
    friction: 1.2966449324070264
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8892716417127
    displacement:
    - -0.020843652146750033
    - 0.42226118396140455
    - 0.31495869734409393
    turn_deg:
    - -1.8982273250468833
    - -0.8364201376191347
    - 52.38666404526566
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.373028367729725
    onset: 2.354106760232284
    duration: 1.7331168121186484
    rise: 0.4717241863624897
    off_axis_deg: 16.637332274943123
    tremor: 0.032444094573451016
  label: approach
  faults: []
- name: cylinder-approach-11
  object:
    shape: cylinder
    mass: 0.3751824917871881
    friction: 1.1765270697241954
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8292176261153956
    displacement:
    - -0.12191826064332793
    - 0.2070621429236624
    - 0.11506828901092064
    turn_deg:
    - -2.1025531188234594
    - -25.412784048836375
    - -87.24548481033992
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.568895200340602
    onset: 1.6386198967867611
    duration: 1.5084481526387021
    rise: 0.6118375745704048
    off_axis_deg: 1.0855214532736213
    tremor: 0.02909906265443772
  label: approach
  faults: []
- name: cylinder-approach-12
  object:
    shape: cylinder
    mass: 0.23979711463243147
    friction: 1.185820256469043
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0789798481108257
    displacement:
    - -0.0666154820102119
    - 0.5301305361025405
    - -0.0739571211499694
    turn_deg:
    - 0.4820792088971059
    - -8.917332539379366
    - 51.004082816030035
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.767043599562532
    onset: 2.4957763671560995
    duration: 1.2744014353011903
    rise: 0.22832816446192603
    off_axis_deg: 7.798743747666117
    tremor: 0.06399655388131571
  label: approach
  faults: []
- name: cylinder-approach-13
  object:
    shape: cylinder
    mass: 0.1457705162094119
    friction: 1.1703539685895503
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.090229410044831
    displacement:
    - 0.10777468721117218
    - -0.33973978620606643
    - -0.165436773557385
    turn_deg:
    - 19.746426140671204
    - 0.10770425520507199
    - 43.73536891371418
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6577006336566056
    duration: 1.6505583908913626
    rise: 0.6577011086331264
    off_axis_deg: 3.587576433516748
    tremor: 0.03389305954421017
  label: approach
  faults: []
- name: cylinder-approach-14
  object:
    shape: cylinder
    mass: 0.05318222271021993
    friction: 0.9950385163131636
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8558903048393209
    displacement:
    - -0.04340356580057222
    - 0.07869870504200681
    - -0.26079872724737063
    turn_deg:
    - 16.159270531804957
    - 4.502598574003299
    - 14.262579727035998
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.365062464277998
    onset: 2.2025025774165177
    duration: 1.5128672976656619
    rise: 0.33018018436725605
    off_axis_deg: 1.3848051829928165
    tremor: 0.04873163491594138
  label: approach
  faults: []
- name: cylinder-approach-15
  object:
    shape: cylinder
    mass: 0.4134951574687681
    friction: 0.8038467697822349
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8690195532731103
    displacement:
    - -0.2892669537053911
    - -0.07079616408853721
    - 0.047520806930473974
    turn_deg:
    - -10.563684703269606
    - -9.425604330491298
    - 43.82528192758113
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5549742060888314
    onset: 1.7464082115163784
    duration: 1.7166472985862335
    rise: 0.30651111646353396
    off_axis_deg: 17.516101537719656
    tremor: 0.00393044112126165
  label: approach
  faults: []
- name: cylinder-approach-16
  object:
    shape: cylinder
    mass: 0.1667594189374505
    friction: 1.320400227360134
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1623439528693496
    displacement:
    - -0.1567089749200292
    - 0.3044126775141862
    - -0.48947965753806855
    turn_deg:
    - 6.992959074095996
    - -21.432754227275975
    - -29.456004978286828
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.574468997215966
    onset: 1.9371913281507251
    duration: 1.744914457363023
    rise: 0.3538000560852602
    off_axis_deg: 1.040444327742578
    tremor: 0.026060333211816823
  label: approach
  faults: []
- name: cylinder-approach-17
  object:
    shape: cylinder
    mass: 0.344102389958941
    friction: 0.6564304159751274
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2885828743728145
    displacement:
    - -0.5016507801279738
    - 0.31027767541351675
    - 0.10064791581402042
    turn_deg:
    - -1.0874772818376162
    - -5.260341218217461
    - -22.267644068618694
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.505678193319861
    onset: 2.5834088921450435
    duration: 1.8648592871359952
    rise: 0.7834988034882657
    off_axis_deg: 0.3736508535705285
    tremor: 0.023404692418806716
  label: approach
  faults: []
- name: cylinder-approach-18
  object:
    shape: cylinder
    mass: 0.31077957901829784
    friction: 0.8134875902995402
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0522988429662683
    displacement:
    - -0.15935973664687894
    - -0.07982752047140161
    - 0.3868134249416588
    turn_deg:
    - 1.066468348595535
    - 6.158032092019926
    - 16.526097948897686
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.3215708282422436
    duration: 1.7928708340048098
    rise: 0.6446362203479107
    off_axis_deg: 18.857504764978355
    tremor: 0.05428638704502144
  label: approach
  faults: []
- name: cylinder-approach-19
  object:
    shape: cylinder
    mass: 0.20871732928253217
    friction: 0.5312539646900918
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1735413727361446
    displacement:
    - 0.22266514996407294
    - -0.14556473088324015
    - 0.34586857369135093
    turn_deg:
    - 7.05579990542884
    - 1.4261136492742366
    - 80.35011945498962
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5172125655798365
    onset: 2.074505186638246
    duration: 1.728878199753639
    rise: 0.24452786130204784
    off_axis_deg: 11.340800701062829
    tremor: 0.010706392011260927
  label: approach
  faults: []
- name: cylinder-approach-20
  object:
    shape: cylinder
    mass: 0.31026117527238145
    friction: 1.4886133198751892
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8573655078242379
    displacement:
    - 0.34904305245506606
    - 0.17231077125698543
    - -0.23328160318187627
    turn_deg:
    - -1.642354883839109
    - 1.095326966759237
    - 17.672669858720596
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.575163242810113
    duration: 1.6169628071542732
    rise: 0.29618300313026796
    off_axis_deg: 10.265120755778645
    tremor: 0.05394875025528315
  label: approach
  faults: []
- name: cylinder-approach-21
  object:
    shape: cylinder
    mass: 0.3053008031380857
    friction: 1.011842458560853
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.234570804990031
    displacement:
    - -0.28481426209915084
    - -0.423254107314826
    - -0.06942958017699903
    turn_deg:
    - -8.684884333025199
    - -8.963645020170615
    - -64.00554235821006
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.636981646262675
    onset: 2.5827989386844834
    duration: 1.768743229916054
    rise: 0.47939915778279063
    off_axis_deg: 5.202391971682784
    tremor: 0.027878145499501832
  label: approach
  faults: []
- name: cylinder-approach-22
  object:
    shape: cylinder
    mass: 0.28181711391688347
    friction: 0.905418825604082
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0152699699802634
    displacement:
    - 0.0038067047085784543
    - 0.2662723345439401
    - 0.28175582127872745
    turn_deg:
    - -0.05121259104181337
    - 0.04525066119386188
    - -68.1892226687389
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6234734902691508
    onset: 2.0176217449610716
    duration: 2.0532820063115427
    rise: 0.6538817833174912
    off_axis_deg: 5.227138290919735
    tremor: 0.04822081262635974
  label: approach
  faults: []
- name: cylinder-approach-23
  object:
    shape: cylinder
    mass: 0.2813104104138125
    friction: 1.21852105160895
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7170331002329938
    displacement:
    - 0.18655453892270235
    - 0.10974311989175879
    - -0.14376325386351724
    turn_deg:
    - 3.745604771666493
    - -2.0346606390586257
    - -24.108941129163682
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4612278673337746
    onset: 1.5065818486700122
    duration: 1.1227535889925884
    rise: 0.3153035053778122
    off_axis_deg: 8.892628227748494
    tremor: 0.03914032258965999
  label: approach
  faults: []
- name: cylinder-sequence-front-up
  object:
    shape: cylinder
    mass: 0.22492845095341335
    friction: 0.6950609361229789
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
    magnitude: 2.7628540735327474
    onset: 0.5
    duration: 1.2920550362570236
    rise: 0.40062472822419437
    off_axis_deg: 15.187761928442974
    tremor: 0.03092822137298832
  - kind: pull
    direction: up
    magnitude: 1.3692356562329118
    onset: 2.5920550362570234
    duration: 1.1035284764703446
    rise: 0.2960492497403385
    off_axis_deg: 5.804943731977925
    tremor: 0.049621489804833045
  - kind: pull
    direction: back
    magnitude: 3.9861764384237084
    onset: 4.495583512727368
    duration: 1.987059437062312
    rise: 0.6363205031842093
    off_axis_deg: 14.948748880586729
    tremor: 0.01565622685944872
  label: sequence
  faults: []
- name: cylinder-sequence-front-down
  object:
    shape: cylinder
    mass: 0.43877592032147944
    friction: 1.151306289713673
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
    magnitude: 1.026769998317644
    onset: 0.5
    duration: 1.9592317006810984
    rise: 0.4876284929707273
    off_axis_deg: 19.928961575722997
    tremor: 0.0157262410932052
  - kind: pull
    direction: down
    magnitude: 4.892190173020644
    onset: 3.2592317006810987
    duration: 1.9174277986826447
    rise: 0.587404655274095
    off_axis_deg: 11.374023346674978
    tremor: 0.0061456600678368375
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.976659499363743
    duration: 1.6018125942202486
    rise: 0.5352396569124467
    off_axis_deg: 5.332831181277982
    tremor: 0.07939216208453302
  label: sequence
  faults: []
- name: cylinder-sequence-front-twist
  object:
    shape: cylinder
    mass: 0.48511841664479993
    friction: 1.0785615741562395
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
    magnitude: 1.3262779257260884
    onset: 0.5
    duration: 1.6713119016166458
    rise: 0.7438102982879491
    off_axis_deg: 16.61677876108619
    tremor: 0.04820188320430333
  - kind: torque
    axis: yaw
    magnitude: 0.028407822402919482
    onset: 2.9713119016166454
    duration: 1.3684312862112584
    rise: 0.5091312971744617
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.736340522297324
    onset: 5.139743187827904
    duration: 1.5317773126010543
    rise: 0.32147726140908167
    off_axis_deg: 12.189759603471895
    tremor: 0.0575909126025501
  label: sequence
  faults: []
- name: cylinder-sequence-front-bump
  object:
    shape: cylinder
    mass: 0.31053687433507643
    friction: 1.304753976283639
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
    magnitude: 2.341230038537445
    onset: 0.5
    duration: 1.935946127966786
    rise: 0.5842902594253542
    off_axis_deg: 19.9212076892644
    tremor: 0.017676093647376333
  - kind: impulse
    direction: down
    magnitude: 7.835667250304178
    onset: 3.235946127966786
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.443334277502149
    onset: 4.055946127966786
    duration: 1.5508812504981848
    rise: 0.355961403896345
    off_axis_deg: 19.35634666212701
    tremor: 0.05217209503479107
  label: sequence
  faults: []
- name: cylinder-sequence-up-front
  object:
    shape: cylinder
    mass: 0.1957079821067031
    friction: 1.3940571529733583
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
    magnitude: 3.234248696340655
    onset: 0.5
    duration: 1.7355993070699647
    rise: 0.42788480625983183
    off_axis_deg: 19.880214616079993
    tremor: 0.058810232558924015
  - kind: pull
    direction: front
    magnitude: 4.64463900974213
    onset: 3.0355993070699645
    duration: 2.0257504501875263
    rise: 0.7372597257357276
    off_axis_deg: 17.839670367060656
    tremor: 0.05264312451751164
  - kind: pull
    direction: back
    magnitude: 2.7217256590775873
    onset: 5.86134975725749
    duration: 2.067800246591921
    rise: 0.7330436686799076
    off_axis_deg: 19.332287631685002
    tremor: 0.015302250654498568
  label: sequence
  faults: []
- name: cylinder-sequence-up-down
  object:
    shape: cylinder
    mass: 0.32472672112878675
    friction: 1.3375042345779025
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
    magnitude: 3.8704879122682043
    onset: 0.5
    duration: 1.6307964257286474
    rise: 0.6440743320101043
    off_axis_deg: 6.06921979868704
    tremor: 0.004102567881288027
  - kind: pull
    direction: down
    magnitude: 1.5597151162184426
    onset: 2.930796425728647
    duration: 1.1964624467000395
    rise: 0.350912520457571
    off_axis_deg: 0.1503431369535524
    tremor: 0.06511871122890849
  - kind: pull
    direction: back
    magnitude: 3.733880511416966
    onset: 4.927258872428687
    duration: 1.259224478896205
    rise: 0.23656918733375282
    off_axis_deg: 5.711571315540358
    tremor: 0.007467104242078291
  label: sequence
  faults: []
- name: cylinder-sequence-up-twist
  object:
    shape: cylinder
    mass: 0.2847225859218157
    friction: 0.8198523856131441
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
    magnitude: 3.1911700665385387
    onset: 0.5
    duration: 1.8427870338920185
    rise: 0.351885585590279
    off_axis_deg: 13.274919596861155
    tremor: 0.03706099353152831
  - kind: torque
    axis: -roll
    magnitude: 0.01539964670643651
    onset: 3.1427870338920183
    duration: 1.4236894077326856
    rise: 0.4867350807262459
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.935219181920326
    onset: 5.3664764416247035
    duration: 1.65955083721803
    rise: 0.20692046217104362
    off_axis_deg: 15.603463660986662
    tremor: 0.043931356177919566
  label: sequence
  faults: []
- name: cylinder-sequence-up-bump
  object:
    shape: cylinder
    mass: 0.10700423850532134
    friction: 1.2210053781676016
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
    magnitude: 3.8106922850224354
    onset: 0.5
    duration: 1.982990059694782
    rise: 0.7467888671497724
    off_axis_deg: 4.545425646522001
    tremor: 0.0355833974036227
  - kind: impulse
    direction: back
    magnitude: 6.631622172263706
    onset: 3.2829900596947823
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.102990059694783
    duration: 1.2453415924298947
    rise: 0.411633946696339
    off_axis_deg: 14.236466853327014
    tremor: 0.017928416307250065
  label: sequence
  faults: []
- name: cylinder-sequence-down-front
  object:
    shape: cylinder
    mass: 0.48576575629450847
    friction: 1.0087831066284108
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
    magnitude: 2.2988776379829523
    onset: 0.5
    duration: 1.2671819834479914
    rise: 0.46159842793177247
    off_axis_deg: 4.7900834666184045
    tremor: 0.001964772842428513
  - kind: pull
    direction: front
    magnitude: 2.84116518303962
    onset: 2.567181983447991
    duration: 1.177187442351082
    rise: 0.21384758200199866
    off_axis_deg: 4.593016933615717
    tremor: 0.028077739489506984
  - kind: pull
    direction: back
    magnitude: 3.1013657295090407
    onset: 4.544369425799073
    duration: 1.7376125876282018
    rise: 0.49294436495546606
    off_axis_deg: 10.787652679270337
    tremor: 0.032885622553094546
  label: sequence
  faults: []
- name: cylinder-sequence-down-up
  object:
    shape: cylinder
    mass: 0.43132736382818765
    friction: 1.0311420136755896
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
    magnitude: 1.9120745794672636
    onset: 0.5
    duration: 1.6462157488448539
    rise: 0.6821086865093897
    off_axis_deg: 2.879530248290869
    tremor: 0.015981735646937213
  - kind: pull
    direction: up
    magnitude: 2.066785520790474
    onset: 2.946215748844854
    duration: 1.4726054408627447
    rise: 0.3385628484617613
    off_axis_deg: 19.051735963379937
    tremor: 0.03743580517256529
  - kind: pull
    direction: back
    magnitude: 3.3166244509823857
    onset: 5.218821189707598
    duration: 1.645771631560856
    rise: 0.49452786977015745
    off_axis_deg: 0.34887956617807303
    tremor: 0.009326702399777008
  label: sequence
  faults: []
- name: cylinder-sequence-down-twist
  object:
    shape: cylinder
    mass: 0.08035685318074104
    friction: 0.721455026427302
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
    magnitude: 2.7998330861026326
    onset: 0.5
    duration: 1.7145638458407704
    rise: 0.5390277616178404
    off_axis_deg: 12.661298178474688
    tremor: 0.0606063485602664
  - kind: torque
    axis: -yaw
    magnitude: 0.03751120528430322
    onset: 3.0145638458407706
    duration: 1.3476951749094463
    rise: 0.4001109216477948
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.735408921312649
    onset: 5.162259020750217
    duration: 1.745552849300645
    rise: 0.7050056672595837
    off_axis_deg: 19.82420102955358
    tremor: 0.04778028770604362
  label: sequence
  faults: []
- name: cylinder-sequence-down-bump
  object:
    shape: cylinder
    mass: 0.23980582720925642
    friction: 0.692114629986795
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
    magnitude: 2.621693416484573
    onset: 0.5
    duration: 1.2264596183236662
    rise: 0.334785369266439
    off_axis_deg: 14.468882397744698
    tremor: 0.013273937586706159
  - kind: impulse
    direction: front
    magnitude: 4.705276398822386
    onset: 2.526459618323666
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.3464596183236663
    duration: 2.058977126116851
    rise: 0.6469650284061965
    off_axis_deg: 14.967042617267108
    tremor: 0.019774778858277803
  label: sequence
  faults: []
- name: cylinder-sequence-twist-front
  object:
    shape: cylinder
    mass: 0.11994214762866597
    friction: 0.8966416863971197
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
    magnitude: 0.03498456199628326
    onset: 0.5
    duration: 1.4705451844024036
    rise: 0.5071148120718882
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.5709647604112758
    onset: 2.770545184402404
    duration: 2.0074148863682373
    rise: 0.6934602011976507
    off_axis_deg: 3.707734829379181
    tremor: 0.030959999596251883
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.577960070770641
    duration: 1.7686998008185695
    rise: 0.4883757452219302
    off_axis_deg: 19.12071043411836
    tremor: 0.0786503387997041
  label: sequence
  faults: []
- name: cylinder-sequence-twist-up
  object:
    shape: cylinder
    mass: 0.274725326305081
    friction: 1.022807487106671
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
    magnitude: 0.03679946884331702
    onset: 0.5
    duration: 1.187064302366052
    rise: 0.46012006294613267
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.8746637361459646
    onset: 2.4870643023660524
    duration: 1.616085476721662
    rise: 0.2080117032201721
    off_axis_deg: 17.71886597256244
    tremor: 0.03653287616392411
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.903149779087714
    duration: 1.623529294421665
    rise: 0.582743368363096
    off_axis_deg: 12.45359701518591
    tremor: 0.040569717576733125
  label: sequence
  faults: []
- name: cylinder-sequence-twist-down
  object:
    shape: cylinder
    mass: 0.07352106802999386
    friction: 1.2275451700937228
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
    magnitude: 0.01471607313350692
    onset: 0.5
    duration: 1.1491236872628328
    rise: 0.4784826982049437
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.3106249261046155
    onset: 2.4491236872628326
    duration: 1.0357978617273589
    rise: 0.23345673505620101
    off_axis_deg: 17.241356229847728
    tremor: 0.0034232045274330413
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.284921548990192
    duration: 1.9821586553090196
    rise: 0.760329125808777
    off_axis_deg: 19.027103840698608
    tremor: 0.07272051984632386
  label: sequence
  faults: []
- name: cylinder-sequence-twist-bump
  object:
    shape: cylinder
    mass: 0.15834458783228872
    friction: 0.9144839066436252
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
    magnitude: 0.019670700538051596
    onset: 0.5
    duration: 1.3918103806825948
    rise: 0.22697699538047372
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: down
    magnitude: 9.01380220840204
    onset: 2.691810380682595
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.3867456119392947
    onset: 3.5118103806825953
    duration: 1.9047959032977946
    rise: 0.5171876113729867
    off_axis_deg: 2.811752505879299
    tremor: 0.03110007912205073
  label: sequence
  faults: []
- name: cylinder-sequence-bump-front
  object:
    shape: cylinder
    mass: 0.06522340373984661
    friction: 1.1188321414270188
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
    magnitude: 9.56546851950214
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.219532821395808
    onset: 1.32
    duration: 1.2896654890490247
    rise: 0.42491685302619037
    off_axis_deg: 4.121746951727667
    tremor: 0.008956568605298436
  - kind: pull
    direction: back
    magnitude: 2.687224843809043
    onset: 3.409665489049025
    duration: 1.8956396748712059
    rise: 0.6078156005677366
    off_axis_deg: 18.405160798603507
    tremor: 0.03930708671392665
  label: sequence
  faults: []
- name: cylinder-sequence-bump-up
  object:
    shape: cylinder
    mass: 0.20915908064074723
    friction: 1.1058175053710961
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
    magnitude: 8.692021446134449
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.792606549038961
    onset: 1.32
    duration: 1.704482995950183
    rise: 0.7317117354482756
    off_axis_deg: 14.250208583613016
    tremor: 0.07364029236392393
  - kind: pull
    direction: back
    magnitude: 4.433924604644557
    onset: 3.8244829959501834
    duration: 1.2723294121372708
    rise: 0.2657978928177603
    off_axis_deg: 4.0252162296213445
    tremor: 0.0797424486971342
  label: sequence
  faults: []
- name: cylinder-sequence-bump-down
  object:
    shape: cylinder
    mass: 0.3562959401290012
    friction: 1.1491873720581598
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
    magnitude: 6.409307254336253
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.70212061518981
    onset: 1.32
    duration: 2.019426355876453
    rise: 0.5303205991736981
    off_axis_deg: 15.711072714932753
    tremor: 0.0001594406841636964
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.139426355876453
    duration: 1.9993497914756921
    rise: 0.6667374714025422
    off_axis_deg: 7.995022784471953
    tremor: 0.014573182657797598
  label: sequence
  faults: []
- name: cylinder-sequence-bump-twist
  object:
    shape: cylinder
    mass: 0.053038408667510306
    friction: 1.3887770527279177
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
    magnitude: 6.793673631969915
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: yaw
    magnitude: 0.016654361338907117
    onset: 1.32
    duration: 1.4076294361026993
    rise: 0.4200541176771154
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.527629436102699
    duration: 1.9434426709247643
    rise: 0.5572327831686583
    off_axis_deg: 15.106695883675682
    tremor: 0.023433271259136967
  label: sequence
  faults: []
- name: octagonal_prism-back-0
  object:
    shape: octagonal_prism
    mass: 0.1892951914452154
    friction: 1.0960761177805947
  grasp_force: 2.2101965098893235
  sensor_noise: 1.4072707010801084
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
    magnitude: 4.964438918269444
    onset: 0.5
    duration: 1.9523722724440837
    rise: 0.6558546834832795
    off_axis_deg: 2.4973886758950603
    tremor: 0.06124888955812535
  label: back
  faults: []
- name: octagonal_prism-back-1
  object:
    shape: octagonal_prism
    mass: 0.3208875476951669
    friction: 0.991960972154764
  grasp_force: 1.999221076875701
  sensor_noise: 1.63878142551546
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
    magnitude: 3.0584481796233485
    onset: 0.5
    duration: 2.1725742935247014
    rise: 0.6781922986505544
    off_axis_deg: 2.4472986740818503
    tremor: 0.07877026544946744
  label: back
  faults: []
- name: octagonal_prism-back-2
  object:
    shape: octagonal_prism
    mass: 0.11281766811414427
    friction: 1.0067248795039088
  grasp_force: 2.249407341366095
  sensor_noise: 1.2396899172704725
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
    magnitude: 4.760546067223947
    onset: 0.5
    duration: 1.4544329040705393
    rise: 0.3036497246190819
    off_axis_deg: 14.965328764779846
    tremor: 0.04258554806686819
  label: back
  faults: []
- name: octagonal_prism-back-3
  object:
    shape: octagonal_prism
    mass: 0.15980250888832734
    friction: 1.4626429408906532
  grasp_force: 1.9248636842850781
  sensor_noise: 0.9615802009155905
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
    magnitude: 3.1205918293682147
    onset: 0.5
    duration: 2.098615505826058
    rise: 0.7302478980098357
    off_axis_deg: 16.552066301379217
    tremor: 0.053123853473949254
  label: back
  faults: []
- name: octagonal_prism-back-4
  object:
    shape: octagonal_prism
    mass: 0.13240085827538262
    friction: 0.6733202648244088
  grasp_force: 1.9480750695651092
  sensor_noise: 0.6239057096839693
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
    magnitude: 4.043241833322502
    onset: 0.5
    duration: 1.7297421442099374
    rise: 0.43978382846127806
    off_axis_deg: 15.759589515566114
    tremor: 0.07382633697617846
  label: back
  faults: []
- name: octagonal_prism-back-5
  object:
    shape: octagonal_prism
    mass: 0.39143111063345937
    friction: 1.2643754914914855
  grasp_force: 1.9795597165551593
  sensor_noise: 0.7941645147042788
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
    magnitude: 3.846183542785638
    onset: 0.5
    duration: 1.777960068725982
    rise: 0.73960283455177
    off_axis_deg: 18.663508540095187
    tremor: 0.06652965663953944
  label: back
  faults: []
- name: octagonal_prism-back-6
  object:
    shape: octagonal_prism
    mass: 0.3387910027521299
    friction: 1.1736673465495224
  grasp_force: 1.7554270293892915
  sensor_noise: 0.8825192330548656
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
    magnitude: 3.569750287801453
    onset: 0.5
    duration: 1.4747413132815157
    rise: 0.6200635492035227
    off_axis_deg: 7.193047724298474
    tremor: 0.014730805490225558
  label: back
  faults: []
- name: octagonal_prism-back-7
  object:
    shape: octagonal_prism
    mass: 0.05401784071995694
    friction: 1.109847046745486
  grasp_force: 1.8930258818712509
  sensor_noise: 1.5039057060504062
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
    magnitude: 2.058652030717413
    onset: 0.5
    duration: 2.0524809886849567
    rise: 0.6090837505802809
    off_axis_deg: 2.4298582535953517
    tremor: 0.07291548340890242
  label: back
  faults: []
- name: octagonal_prism-back-8
  object:
    shape: octagonal_prism
    mass: 0.36340277730030496
    friction: 1.451214688235312
  grasp_force: 2.134712343587718
  sensor_noise: 1.3892056160055157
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
    magnitude: 2.929704216871367
    onset: 0.5
    duration: 1.3046474849056624
    rise: 0.224783289002351
    off_axis_deg: 17.569720639223767
    tremor: 0.026829823747165193
  label: back
  faults: []
- name: octagonal_prism-back-9
  object:
    shape: octagonal_prism
    mass: 0.3875204436868972
    friction: 0.7727152951296715
  grasp_force: 1.7814778365222481
  sensor_noise: 1.3059225778862893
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
    magnitude: 1.6592149028520127
    onset: 0.5
    duration: 1.2610812326314558
    rise: 0.34748460481861876
    off_axis_deg: 17.683138338167474
    tremor: 0.04784276631289036
  label: back
  faults: []
- name: octagonal_prism-back-10
  object:
    shape: octagonal_prism
    mass: 0.38184453047482664
    friction: 1.0029012611672798
  grasp_force: 2.122096890334401
  sensor_noise: 1.2486693931157007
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
    magnitude: 3.332093534397449
    onset: 0.5
    duration: 2.1823257033653034
    rise: 0.7237492285957148
    off_axis_deg: 19.42214322574527
    tremor: 0.009554446815439733
  label: back
  faults: []
- name: octagonal_prism-back-11
  object:
    shape: octagonal_prism
    mass: 0.10559618913937657
    friction: 0.6865663355686958
  grasp_force: 1.7266406952675526
  sensor_noise: 1.070495207857682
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
    magnitude: 4.681655976486676
    onset: 0.5
    duration: 1.6947956860797855
    rise: 0.695044402640481
    off_axis_deg: 17.91304559135194
    tremor: 0.018816629418762575
  label: back
  faults: []
- name: octagonal_prism-back-12
  object:
    shape: octagonal_prism
    mass: 0.1422120947275371
    friction: 0.9520534282166528
  grasp_force: 2.1148982222839594
  sensor_noise: 1.7189633517599452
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
    magnitude: 1.117294055807886
    onset: 0.5
    duration: 1.6496771932865832
    rise: 0.5173915401524404
    off_axis_deg: 0.37701447168955404
    tremor: 0.058327509440621324
  label: back
  faults: []
- name: octagonal_prism-back-13
  object:
    shape: octagonal_prism
    mass: 0.3160453078094301
    friction: 1.084706797353518
  grasp_force: 1.867056806925947
  sensor_noise: 1.9531383127426047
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
    magnitude: 4.7780652245925985
    onset: 0.5
    duration: 1.7801666628853476
    rise: 0.4986959197454501
    off_axis_deg: 1.297288569770958
    tremor: 0.018950176848793313
  label: back
  faults: []
- name: octagonal_prism-back-14
  object:
    shape: octagonal_prism
    mass: 0.32107636571755516
    friction: 1.206631393647676
  grasp_force: 2.010380055622852
  sensor_noise: 1.583881057027134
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
    magnitude: 2.7048598630679788
    onset: 0.5
    duration: 1.6157611649352153
    rise: 0.36537264238604594
    off_axis_deg: 19.693433189561485
    tremor: 0.05248346923933106
  label: back
  faults: []
- name: octagonal_prism-back-15
  object:
    shape: octagonal_prism
    mass: 0.22437506111043692
    friction: 0.7022595385511927
  grasp_force: 2.2049122093149363
  sensor_noise: 1.3956659111663754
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
    magnitude: 3.0624234707507707
    onset: 0.5
    duration: 1.407437282343761
    rise: 0.5245253921179873
    off_axis_deg: 17.049548179886596
    tremor: 0.006380930670091179
  label: back
  faults: []
- name: octagonal_prism-back-16
  object:
    shape: octagonal_prism
    mass: 0.1482632185512905
    friction: 1.2212231663636701
  grasp_force: 1.986860683695641
  sensor_noise: 1.3163539878169137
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
    magnitude: 4.939295304808237
    onset: 0.5
    duration: 2.009177024605664
    rise: 0.6594287511655366
    off_axis_deg: 4.302578774291462
    tremor: 0.07385862090447684
  label: back
  faults: []
- name: octagonal_prism-back-17
  object:
    shape: octagonal_prism
    mass: 0.18284896567664716
    friction: 0.6127251421169466
  grasp_force: 1.8668786818371912
  sensor_noise: 0.5601233153472719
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
    magnitude: 1.786346628986481
    onset: 0.5
    duration: 1.9176162984305924
    rise: 0.5958182464125626
    off_axis_deg: 17.594596433433225
    tremor: 0.03181241340534989
  label: back
  faults: []
- name: octagonal_prism-back-18
  object:
    shape: octagonal_prism
    mass: 0.09550331045574656
    friction: 0.6070525124187114
  grasp_force: 2.0850257165270576
  sensor_noise: 1.1383479331548623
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
    magnitude: 3.4984634083347435
    onset: 0.5
    duration: 2.0962009232376864
    rise: 0.6334206081411967
    off_axis_deg: 0.9316276266995582
    tremor: 0.010028827153031194
  label: back
  faults: []
- name: octagonal_prism-back-19
  object:
    shape: octagonal_prism
    mass: 0.2411949849916437
    friction: 1.3635299826513023
  grasp_force: 2.2336768222937957
  sensor_noise: 1.0580344758634548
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
    magnitude: 4.818011561104333
    onset: 0.5
    duration: 2.153883105598094
    rise: 0.6963328783581655
    off_axis_deg: 4.61650750236087
    tremor: 0.0006973041021249227
  label: back
  faults: []
- name: octagonal_prism-back-20
  object:
    shape: octagonal_prism
    mass: 0.179856710747208
    friction: 0.666801497267901
  grasp_force: 2.1388313840057425
  sensor_noise: 0.9576232122829378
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
    magnitude: 2.178474928570236
    onset: 0.5
    duration: 1.6042303450363986
    rise: 0.2852403651779781
    off_axis_deg: 0.4675989805197367
    tremor: 0.07802854550560992
  label: back
  faults: []
- name: octagonal_prism-back-21
  object:
    shape: octagonal_prism
    mass: 0.08897434791558093
    friction: 0.5044155700935847
  grasp_force: 1.8575607002479575
  sensor_noise: 0.7852126807481331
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
    magnitude: 2.1386257721931132
    onset: 0.5
    duration: 1.8568368416039909
    rise: 0.4435109485585878
    off_axis_deg: 16.466575988826662
    tremor: 0.07882427700920934
  label: back
  faults: []
- name: octagonal_prism-back-22
  object:
    shape: octagonal_prism
    mass: 0.25354852379771486
    friction: 1.4636532194380956
  grasp_force: 2.1152579231457618
  sensor_noise: 1.651850585855551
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
    magnitude: 3.111439924052328
    onset: 0.5
    duration: 1.6470385016470517
    rise: 0.3500010018513141
    off_axis_deg: 13.908310270143737
    tremor: 0.07815146488706753
  label: back
  faults: []
- name: octagonal_prism-back-23
  object:
    shape: octagonal_prism
    mass: 0.479212938776762
    friction: 0.9242060636397517
  grasp_force: 2.02499001410575
  sensor_noise: 0.648797687617148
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
    magnitude: 2.4482679020005125
    onset: 0.5
    duration: 1.880020098139209
    rise: 0.7482811732090062
    off_axis_deg: 18.969205480809606
    tremor: 0.01297265226917559
  label: back
  faults: []
- name: octagonal_prism-front-0
  object:
    shape: octagonal_prism
    mass: 0.26347761507548834
    friction: 1.1132998767466096
  grasp_force: 1.9637321999199413
  sensor_noise: 1.5291728632774004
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
    magnitude: 1.754757747579856
    onset: 0.5
    duration: 2.065499952147393
    rise: 0.7907412715951485
    off_axis_deg: 16.27458967431404
    tremor: 0.00630976023821412
  label: front
  faults: []
- name: octagonal_prism-front-1
  object:
    shape: octagonal_prism
    mass: 0.09136125412721875
    friction: 1.1531001133996253
  grasp_force: 1.7845118641968973
  sensor_noise: 0.6846039257556427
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
    magnitude: 2.380797399880826
    onset: 0.5
    duration: 1.61867365641809
    rise: 0.228573864667442
    off_axis_deg: 18.423153727111657
    tremor: 0.06246731116081379
  label: front
  faults: []
- name: octagonal_prism-front-2
  object:
    shape: octagonal_prism
    mass: 0.2857278425588471
    friction: 1.1104384918606158
  grasp_force: 2.0975718361985503
  sensor_noise: 0.5369968372853697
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
    magnitude: 3.527870110195522
    onset: 0.5
    duration: 1.539628500400305
    rise: 0.26190399832833117
    off_axis_deg: 15.31816076637325
    tremor: 0.06474017443998074
  label: front
  faults: []
- name: octagonal_prism-front-3
  object:
    shape: octagonal_prism
    mass: 0.3496070355626742
    friction: 0.8722868552763712
  grasp_force: 2.199174024874421
  sensor_noise: 1.9187942458094662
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
    magnitude: 3.0707441503745203
    onset: 0.5
    duration: 1.4145025374891778
    rise: 0.30523895379479393
    off_axis_deg: 12.988907646994846
    tremor: 0.07674310976836102
  label: front
  faults: []
- name: octagonal_prism-front-4
  object:
    shape: octagonal_prism
    mass: 0.1260656240431205
    friction: 1.0399770071592358
  grasp_force: 2.1138365389446743
  sensor_noise: 1.7169021676870186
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
    magnitude: 1.0575053407024537
    onset: 0.5
    duration: 1.98563469134525
    rise: 0.6440968753111855
    off_axis_deg: 0.11119349614735485
    tremor: 0.06657017626654352
  label: front
  faults: []
- name: octagonal_prism-front-5
  object:
    shape: octagonal_prism
    mass: 0.3361811184975817
    friction: 0.5299954491863762
  grasp_force: 1.8058080716616085
  sensor_noise: 1.7111344030483637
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
    magnitude: 4.035093696632229
    onset: 0.5
    duration: 2.204432115441059
    rise: 0.7481084935543929
    off_axis_deg: 11.723980510597233
    tremor: 0.0006329926209889792
  label: front
  faults: []
- name: octagonal_prism-front-6
  object:
    shape: octagonal_prism
    mass: 0.34116208450029273
    friction: 0.8148750070609614
  grasp_force: 1.9184078047577624
  sensor_noise: 1.7273472088676096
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
    magnitude: 3.167705417227725
    onset: 0.5
    duration: 1.9167153007316755
    rise: 0.467387627032739
    off_axis_deg: 2.4058236704298674
    tremor: 0.0029334621423023144
  label: front
  faults: []
- name: octagonal_prism-front-7
  object:
    shape: octagonal_prism
    mass: 0.34561515016025834
    friction: 0.7989761412819862
  grasp_force: 2.0828329926119755
  sensor_noise: 0.8684019175210898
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
    magnitude: 4.446700067973985
    onset: 0.5
    duration: 1.7095011762732137
    rise: 0.4601085361290336
    off_axis_deg: 1.4283112118647678
    tremor: 0.05682923801024362
  label: front
  faults: []
- name: octagonal_prism-front-8
  object:
    shape: octagonal_prism
    mass: 0.26355709612813516
    friction: 0.7791699319011661
  grasp_force: 1.942972615171659
  sensor_noise: 0.9089471075463222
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
    magnitude: 4.0605639796655355
    onset: 0.5
    duration: 1.305495846518917
    rise: 0.43815749072320487
    off_axis_deg: 15.334564532673944
    tremor: 0.07465135630873303
  label: front
  faults: []
- name: octagonal_prism-front-9
  object:
    shape: octagonal_prism
    mass: 0.4429291695610939
    friction: 0.67245381874994
  grasp_force: 2.2546042499692778
  sensor_noise: 0.6931275543954437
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
    magnitude: 4.464214088026562
    onset: 0.5
    duration: 2.106146705260396
    rise: 0.7047564444875511
    off_axis_deg: 6.638836861591473
    tremor: 0.07331386358448444
  label: front
  faults: []
- name: octagonal_prism-front-10
  object:
    shape: octagonal_prism
    mass: 0.433438166890069
    friction: 1.1801123367100987
  grasp_force: 1.9621281668860804
  sensor_noise: 1.588845607338565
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
    magnitude: 4.506810337709187
    onset: 0.5
    duration: 1.641121033118317
    rise: 0.7779168458159007
    off_axis_deg: 18.4978853276454
    tremor: 0.07018493297360133
  label: front
  faults: []
- name: octagonal_prism-front-11
  object:
    shape: octagonal_prism
    mass: 0.4723380131636752
    friction: 1.141775282794225
  grasp_force: 1.8419157009263203
  sensor_noise: 1.265209175934005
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
    magnitude: 1.5192994918328733
    onset: 0.5
    duration: 1.9414698092932403
    rise: 0.7762362521275887
    off_axis_deg: 16.503797221054626
    tremor: 0.05193571245988435
  label: front
  faults: []
- name: octagonal_prism-front-12
  object:
    shape: octagonal_prism
    mass: 0.4694743600036626
    friction: 1.4240671242551128
  grasp_force: 2.0050974786228313
  sensor_noise: 1.0825820711833785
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
    magnitude: 4.557034418675282
    onset: 0.5
    duration: 1.5491322603793272
    rise: 0.4734993583161477
    off_axis_deg: 9.086439989189728
    tremor: 0.04343425783702425
  label: front
  faults: []
- name: octagonal_prism-front-13
  object:
    shape: octagonal_prism
    mass: 0.32052674021559274
    friction: 1.150709081801976
  grasp_force: 1.9410897375352696
  sensor_noise: 1.1967062868852834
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
    magnitude: 2.316041637325304
    onset: 0.5
    duration: 1.7536901609332294
    rise: 0.4983584416050426
    off_axis_deg: 6.946588019761693
    tremor: 0.034400860839795454
  label: front
  faults: []
- name: octagonal_prism-front-14
  object:
    shape: octagonal_prism
    mass: 0.2181858599795135
    friction: 0.8272142100756777
  grasp_force: 2.2576234876692842
  sensor_noise: 1.2223335775045518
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
    magnitude: 2.1441730214285863
    onset: 0.5
    duration: 1.1935917792616069
    rise: 0.2600515837973929
    off_axis_deg: 18.99212706183318
    tremor: 0.0615079073849824
  label: front
  faults: []
- name: octagonal_prism-front-15
  object:
    shape: octagonal_prism
    mass: 0.09098309849354921
    friction: 0.6375106766078456
  grasp_force: 1.937496896961069
  sensor_noise: 1.5797279823902195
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
    magnitude: 3.8276529964308232
    onset: 0.5
    duration: 1.4729644683196388
    rise: 0.5201963449448563
    off_axis_deg: 14.185974713826573
    tremor: 0.031250399067776664
  label: front
  faults: []
- name: octagonal_prism-front-16
  object:
    shape: octagonal_prism
    mass: 0.21934869745349167
    friction: 0.737798977885276
  grasp_force: 1.7358675909079018
  sensor_noise: 1.4918702907334622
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
    magnitude: 1.1122247357806194
    onset: 0.5
    duration: 2.049919863084181
    rise: 0.7700981744828892
    off_axis_deg: 7.579121602044023
    tremor: 0.06691025197366751
  label: front
  faults: []
- name: octagonal_prism-front-17
  object:
    shape: octagonal_prism
    mass: 0.35723116082040957
    friction: 0.984658140031879
  grasp_force: 2.276564975959735
  sensor_noise: 1.0962795383112909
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
    magnitude: 2.5065259684073533
    onset: 0.5
    duration: 1.7354554323290179
    rise: 0.2419696568388937
    off_axis_deg: 9.806921638801462
    tremor: 0.06523717366227935
  label: front
  faults: []
- name: octagonal_prism-front-18
  object:
    shape: octagonal_prism
    mass: 0.12156976421840221
    friction: 1.3681217013292302
  grasp_force: 1.8170779847185343
  sensor_noise: 1.2622631596590677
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
    magnitude: 2.1289264128390974
    onset: 0.5
    duration: 1.8516753860653663
    rise: 0.5051732878145887
    off_axis_deg: 12.009423241743045
    tremor: 0.00557651520011996
  label: front
  faults: []
- name: octagonal_prism-front-19
  object:
    shape: octagonal_prism
    mass: 0.39246309088954245
    friction: 1.1292112923785216
  grasp_force: 1.9462816657456203
  sensor_noise: 1.92095903969589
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
    magnitude: 2.4530374280843703
    onset: 0.5
    duration: 1.450230510077363
    rise: 0.5453767818167883
    off_axis_deg: 3.7199913447406785
    tremor: 0.047869459868421574
  label: front
  faults: []
- name: octagonal_prism-front-20
  object:
    shape: octagonal_prism
    mass: 0.19646375394912907
    friction: 1.3620361323911312
  grasp_force: 1.7233218002378534
  sensor_noise: 1.9922440404059079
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
    magnitude: 3.535991468982441
    onset: 0.5
    duration: 1.8633274681293457
    rise: 0.7580752594187519
    off_axis_deg: 4.649952437025524
    tremor: 0.03176077048835721
  label: front
  faults: []
- name: octagonal_prism-front-21
  object:
    shape: octagonal_prism
    mass: 0.2739132938726357
    friction: 1.4219060654752065
  grasp_force: 2.1099380759934765
  sensor_noise: 1.0456268548550678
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
    magnitude: 3.3399358007597395
    onset: 0.5
    duration: 1.302989534136767
    rise: 0.3608845242600583
    off_axis_deg: 11.93417082725813
    tremor: 0.021760196033577595
  label: front
  faults: []
- name: octagonal_prism-front-22
  object:
    shape: octagonal_prism
    mass: 0.25186084070791404
    friction: 1.055045684866863
  grasp_force: 2.2073654260174465
  sensor_noise: 1.6354439603503286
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
    magnitude: 3.81628836749278
    onset: 0.5
    duration: 1.4785887041410717
    rise: 0.36530684079217957
    off_axis_deg: 6.908498031198529
    tremor: 0.04368341545650385
  label: front
  faults: []
- name: octagonal_prism-front-23
  object:
    shape: octagonal_prism
    mass: 0.32806896127413016
    friction: 0.7243635073502973
  grasp_force: 1.9509851078271236
  sensor_noise: 0.5223593070571275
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
    magnitude: 2.902623236563558
    onset: 0.5
    duration: 1.8864373549586577
    rise: 0.6897964807941221
    off_axis_deg: 10.705100345013275
    tremor: 0.05431432761867108
  label: front
  faults: []
- name: octagonal_prism-up-0
  object:
    shape: octagonal_prism
    mass: 0.29278849597874795
    friction: 1.3685591824571168
  grasp_force: 1.9715730311019088
  sensor_noise: 1.1789519434846278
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
    magnitude: 1.292116674983248
    onset: 0.5
    duration: 1.9776574010447368
    rise: 0.6142337496673625
    off_axis_deg: 14.484902144501248
    tremor: 0.06959390859338795
  label: up
  faults: []
- name: octagonal_prism-up-1
  object:
    shape: octagonal_prism
    mass: 0.2743365997683409
    friction: 0.5864458136228244
  grasp_force: 1.9317846693514893
  sensor_noise: 1.8551845056664686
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
    magnitude: 2.9981603959424854
    onset: 0.5
    duration: 1.826897722461104
    rise: 0.35250253834406287
    off_axis_deg: 7.124264360246841
    tremor: 0.03887306818352478
  label: up
  faults: []
- name: octagonal_prism-up-2
  object:
    shape: octagonal_prism
    mass: 0.22842140103864123
    friction: 0.6294464502318299
  grasp_force: 1.8933569695351011
  sensor_noise: 0.9183502984505667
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
    magnitude: 3.6819673049242523
    onset: 0.5
    duration: 1.4249652883559625
    rise: 0.33575265210020444
    off_axis_deg: 11.172840608602444
    tremor: 0.030959067440680475
  label: up
  faults: []
- name: octagonal_prism-up-3
  object:
    shape: octagonal_prism
    mass: 0.39245733210940065
    friction: 0.8593068431992695
  grasp_force: 1.9109673461589929
  sensor_noise: 0.9781574652319913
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
    magnitude: 2.127277619660031
    onset: 0.5
    duration: 1.768267804210465
    rise: 0.6337783618414805
    off_axis_deg: 11.194005897984065
    tremor: 0.05913662802793661
  label: up
  faults: []
- name: octagonal_prism-up-4
  object:
    shape: octagonal_prism
    mass: 0.4553176834514468
    friction: 0.817103975405538
  grasp_force: 2.144099873270514
  sensor_noise: 1.6083498104157743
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
    magnitude: 1.8918577626733142
    onset: 0.5
    duration: 1.6275471645791943
    rise: 0.230193441516423
    off_axis_deg: 7.845563092825573
    tremor: 0.042342602660974234
  label: up
  faults: []
- name: octagonal_prism-up-5
  object:
    shape: octagonal_prism
    mass: 0.11266350632576547
    friction: 0.6276775725274367
  grasp_force: 1.789463893554646
  sensor_noise: 1.1251460378757718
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
    magnitude: 3.148172761578739
    onset: 0.5
    duration: 1.988922383639773
    rise: 0.7755358101518697
    off_axis_deg: 8.555541423267467
    tremor: 0.059323431920450496
  label: up
  faults: []
- name: octagonal_prism-up-6
  object:
    shape: octagonal_prism
    mass: 0.07303129520369625
    friction: 0.94898553676755
  grasp_force: 1.9284272481576186
  sensor_noise: 1.0249284748986969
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
    magnitude: 3.7058775560815
    onset: 0.5
    duration: 2.0420944297857018
    rise: 0.7487061783279936
    off_axis_deg: 3.120300891217691
    tremor: 0.05662310640349527
  label: up
  faults: []
- name: octagonal_prism-up-7
  object:
    shape: octagonal_prism
    mass: 0.13166315019881047
    friction: 0.5151131312615865
  grasp_force: 2.2685403436707796
  sensor_noise: 1.6001044518502643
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
    magnitude: 1.1707025052921178
    onset: 0.5
    duration: 1.4638516185528452
    rise: 0.4742392164599925
    off_axis_deg: 17.932157878955607
    tremor: 0.004558789425896901
  label: up
  faults: []
- name: octagonal_prism-up-8
  object:
    shape: octagonal_prism
    mass: 0.3653016392157845
    friction: 0.5204318053126099
  grasp_force: 2.040752425046313
  sensor_noise: 1.3243978805022936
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
    magnitude: 1.7875152487824835
    onset: 0.5
    duration: 2.133176381913895
    rise: 0.7038087915788982
    off_axis_deg: 13.921583173863961
    tremor: 0.0725412364421405
  label: up
  faults: []
- name: octagonal_prism-up-9
  object:
    shape: octagonal_prism
    mass: 0.47615382326116146
    friction: 1.1165578200239117
  grasp_force: 2.276089068988383
  sensor_noise: 1.2441659841158383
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
    magnitude: 1.1148997149998467
    onset: 0.5
    duration: 1.7405236144859924
    rise: 0.6250931643229558
    off_axis_deg: 12.67868929744051
    tremor: 0.044636784414183985
  label: up
  faults: []
- name: octagonal_prism-up-10
  object:
    shape: octagonal_prism
    mass: 0.19309357228005292
    friction: 0.5113459883112225
  grasp_force: 2.222145996414381
  sensor_noise: 0.7737968512885178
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
    magnitude: 1.547240978519877
    onset: 0.5
    duration: 1.7563349663723866
    rise: 0.5846661612234705
    off_axis_deg: 15.595035768315086
    tremor: 0.05570996503344463
  label: up
  faults: []
- name: octagonal_prism-up-11
  object:
    shape: octagonal_prism
    mass: 0.07699775932025134
    friction: 1.4008605476594287
  grasp_force: 1.9670327095713
  sensor_noise: 1.4625593324022805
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
    magnitude: 1.5390695230334157
    onset: 0.5
    duration: 1.6328388845627058
    rise: 0.7738509763490533
    off_axis_deg: 18.308661787636538
    tremor: 0.02124173087127893
  label: up
  faults: []
- name: octagonal_prism-up-12
  object:
    shape: octagonal_prism
    mass: 0.4685726189025534
    friction: 0.6998049646160385
  grasp_force: 2.19749980561656
  sensor_noise: 1.6735590323421123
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
    magnitude: 3.0310952102050015
    onset: 0.5
    duration: 1.873405932126531
    rise: 0.6686335994817032
    off_axis_deg: 4.0023951555021675
    tremor: 0.03158512480994956
  label: up
  faults: []
- name: octagonal_prism-up-13
  object:
    shape: octagonal_prism
    mass: 0.4174231339865778
    friction: 1.4213421748371584
  grasp_force: 2.247227522173348
  sensor_noise: 0.7092780890717528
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
    magnitude: 1.4117749158298034
    onset: 0.5
    duration: 1.6526882957465667
    rise: 0.5892551260800624
    off_axis_deg: 13.996850719101468
    tremor: 0.04597213222092081
  label: up
  faults: []
- name: octagonal_prism-up-14
  object:
    shape: octagonal_prism
    mass: 0.4064453940875071
    friction: 1.369668304461734
  grasp_force: 2.0021076549042487
  sensor_noise: 1.870550140494064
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
    magnitude: 1.0514152219560735
    onset: 0.5
    duration: 1.4857482429677349
    rise: 0.6113387143140575
    off_axis_deg: 7.256005854470353
    tremor: 0.06172130748341484
  label: up
  faults: []
- name: octagonal_prism-up-15
  object:
    shape: octagonal_prism
    mass: 0.40057514070510963
    friction: 1.3647625657362852
  grasp_force: 1.7708878284445337
  sensor_noise: 1.312112756144654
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
    magnitude: 1.8311825476442682
    onset: 0.5
    duration: 1.849880504944116
    rise: 0.46745252264572906
    off_axis_deg: 11.11181699902848
    tremor: 0.06101403619677294
  label: up
  faults: []
- name: octagonal_prism-up-16
  object:
    shape: octagonal_prism
    mass: 0.11360101191871078
    friction: 0.8475387924745593
  grasp_force: 1.8754501492858273
  sensor_noise: 0.8470216336607822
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
    magnitude: 3.196371941994459
    onset: 0.5
    duration: 1.569963852679698
    rise: 0.6955677189419408
    off_axis_deg: 7.139739676283412
    tremor: 0.07023430776603147
  label: up
  faults: []
- name: octagonal_prism-up-17
  object:
    shape: octagonal_prism
    mass: 0.4566006905897061
    friction: 0.9819477010012659
  grasp_force: 1.7577717079043922
  sensor_noise: 1.2693308031030937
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
    magnitude: 3.2953840605628084
    onset: 0.5
    duration: 1.9142723946818185
    rise: 0.5265935252498231
    off_axis_deg: 14.000298039694526
    tremor: 0.016770123467546236
  label: up
  faults: []
- name: octagonal_prism-up-18
  object:
    shape: octagonal_prism
    mass: 0.1119349592955661
    friction: 1.1315561717307159
  grasp_force: 1.9719074403546137
  sensor_noise: 1.9184772125096148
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
    magnitude: 1.038084150430639
    onset: 0.5
    duration: 1.6604171937346586
    rise: 0.7082202102872861
    off_axis_deg: 16.472741886973385
    tremor: 0.04684382962356451
  label: up
  faults: []
- name: octagonal_prism-up-19
  object:
    shape: octagonal_prism
    mass: 0.18023267897339507
    friction: 1.2427250922614177
  grasp_force: 2.069890232404796
  sensor_noise: 0.8781633134725373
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
    magnitude: 4.179765402344669
    onset: 0.5
    duration: 1.4525857839182021
    rise: 0.4930913928770441
    off_axis_deg: 8.314293191110762
    tremor: 0.007730246943437944
  label: up
  faults: []
- name: octagonal_prism-up-20
  object:
    shape: octagonal_prism
    mass: 0.3993528206836171
    friction: 0.5918562347970987
  grasp_force: 2.2135460334666877
  sensor_noise: 1.323980542905284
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
    magnitude: 2.7795021173580605
    onset: 0.5
    duration: 1.796899304708305
    rise: 0.5636108728444992
    off_axis_deg: 12.367209570180568
    tremor: 0.03635568423387966
  label: up
  faults: []
- name: octagonal_prism-up-21
  object:
    shape: octagonal_prism
    mass: 0.3836003056894913
    friction: 0.5214173883921347
  grasp_force: 2.208012825012785
  sensor_noise: 0.8699441727701414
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
    magnitude: 1.147653382146458
    onset: 0.5
    duration: 1.2067469663270747
    rise: 0.39464220529216676
    off_axis_deg: 3.9639552981441417
    tremor: 0.05487211905794195
  label: up
  faults: []
- name: octagonal_prism-up-22
  object:
    shape: octagonal_prism
    mass: 0.36847027482383105
    friction: 0.7518980414628132
  grasp_force: 2.1701408200333447
  sensor_noise: 0.7256055534767266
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
    magnitude: 2.7491033904711424
    onset: 0.5
    duration: 1.4328796188513677
    rise: 0.2973999392470738
    off_axis_deg: 3.0875932494105807
    tremor: 0.0015495695364640127
  label: up
  faults: []
- name: octagonal_prism-up-23
  object:
    shape: octagonal_prism
    mass: 0.05779504897210189
    friction: 1.215020552108215
  grasp_force: 2.2433728879266006
  sensor_noise: 0.5273972604094639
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
    magnitude: 2.1434985834928
    onset: 0.5
    duration: 1.8207442058837242
    rise: 0.395688576835437
    off_axis_deg: 17.501108920580524
    tremor: 0.0019485495847164013
  label: up
  faults: []
- name: octagonal_prism-down-0
  object:
    shape: octagonal_prism
    mass: 0.44620973153418286
    friction: 1.1185273322126734
  grasp_force: 1.782461929654302
  sensor_noise: 1.3720888872512171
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
    magnitude: 2.921008167813324
    onset: 0.5
    duration: 1.41044794847847
    rise: 0.3176608086460942
    off_axis_deg: 16.504236125029717
    tremor: 0.034647229402142536
  label: down
  faults: []
- name: octagonal_prism-down-1
  object:
    shape: octagonal_prism
    mass: 0.3717180651015257
    friction: 1.2404368469291838
  grasp_force: 2.008135804528687
  sensor_noise: 1.4399425212207433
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
    magnitude: 1.986215205460232
    onset: 0.5
    duration: 1.7534109374384317
    rise: 0.7044998223514867
    off_axis_deg: 11.098707619014036
    tremor: 0.010635334493591806
  label: down
  faults: []
- name: octagonal_prism-down-2
  object:
    shape: octagonal_prism
    mass: 0.22919783409454492
    friction: 0.5554679039742825
  grasp_force: 1.9458965835545838
  sensor_noise: 1.591780847376259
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
    magnitude: 3.304613052791476
    onset: 0.5
    duration: 1.2651182980274642
    rise: 0.4295726520195339
    off_axis_deg: 12.477945474556197
    tremor: 0.05886473026757013
  label: down
  faults: []
- name: octagonal_prism-down-3
  object:
    shape: octagonal_prism
    mass: 0.40064580667701044
    friction: 1.0276193192658547
  grasp_force: 1.8408996841171057
  sensor_noise: 1.4881552070458834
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
    magnitude: 1.0151425602114292
    onset: 0.5
    duration: 1.8086974762132169
    rise: 0.41675820020876975
    off_axis_deg: 18.89138573858903
    tremor: 0.018520970505282862
  label: down
  faults: []
- name: octagonal_prism-down-4
  object:
    shape: octagonal_prism
    mass: 0.056258610666445094
    friction: 1.250014712986206
  grasp_force: 2.2622411071468664
  sensor_noise: 1.8683296439292767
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
    magnitude: 2.5826346343079623
    onset: 0.5
    duration: 1.9798673891688694
    rise: 0.5011922231414714
    off_axis_deg: 13.661390626121303
    tremor: 0.007294485546252476
  label: down
  faults: []
- name: octagonal_prism-down-5
  object:
    shape: octagonal_prism
    mass: 0.27667038055692406
    friction: 1.0915346158074022
  grasp_force: 1.923242840497225
  sensor_noise: 1.1002557417251797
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
    magnitude: 3.0253081034123017
    onset: 0.5
    duration: 1.641980954805112
    rise: 0.6579704789757231
    off_axis_deg: 2.8394549523039547
    tremor: 0.02295496484489325
  label: down
  faults: []
- name: octagonal_prism-down-6
  object:
    shape: octagonal_prism
    mass: 0.2547654970589921
    friction: 0.5138559394107829
  grasp_force: 2.220716494800987
  sensor_noise: 1.8295289098409546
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
    magnitude: 2.2635867587199936
    onset: 0.5
    duration: 1.749716688153945
    rise: 0.4418989318160988
    off_axis_deg: 11.44817086091493
    tremor: 0.008205272863825224
  label: down
  faults: []
- name: octagonal_prism-down-7
  object:
    shape: octagonal_prism
    mass: 0.06798820902853003
    friction: 1.3078416860143953
  grasp_force: 1.8860538696101354
  sensor_noise: 0.7673750271550229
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
    magnitude: 3.9801400770662636
    onset: 0.5
    duration: 1.8488485884693362
    rise: 0.6025794366427211
    off_axis_deg: 0.16870900162239133
    tremor: 0.05129287719178925
  label: down
  faults: []
- name: octagonal_prism-down-8
  object:
    shape: octagonal_prism
    mass: 0.2005051965223787
    friction: 0.7345486641602298
  grasp_force: 2.162423000314591
  sensor_noise: 0.6490556711133638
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
    magnitude: 3.244412407831955
    onset: 0.5
    duration: 1.682258537486506
    rise: 0.5123051164396752
    off_axis_deg: 1.2079525104455113
    tremor: 0.07078789417830293
  label: down
  faults: []
- name: octagonal_prism-down-9
  object:
    shape: octagonal_prism
    mass: 0.27049417012247523
    friction: 0.5440303394620101
  grasp_force: 2.0758366508930037
  sensor_noise: 1.4305555303792001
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
    magnitude: 1.0967642601900933
    onset: 0.5
    duration: 1.7660355056880794
    rise: 0.5578745781176624
    off_axis_deg: 11.783190229882457
    tremor: 0.03837818941617036
  label: down
  faults: []
- name: octagonal_prism-down-10
  object:
    shape: octagonal_prism
    mass: 0.46111792678811564
    friction: 0.6031020002511998
  grasp_force: 2.162389968275687
  sensor_noise: 1.5639513949876267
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
    magnitude: 1.0878200590264173
    onset: 0.5
    duration: 1.6897732651726753
    rise: 0.7349891955003327
    off_axis_deg: 6.726124800131135
    tremor: 0.06079762062999272
  label: down
  faults: []
- name: octagonal_prism-down-11
  object:
    shape: octagonal_prism
    mass: 0.12184520850786648
    friction: 1.1570102016375077
  grasp_force: 2.1457587018382647
  sensor_noise: 1.6451912867619374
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
    magnitude: 4.988850711241153
    onset: 0.5
    duration: 1.3684095235111644
    rise: 0.24600144019912118
    off_axis_deg: 12.515584478295864
    tremor: 0.07597873303353529
  label: down
  faults: []
- name: octagonal_prism-down-12
  object:
    shape: octagonal_prism
    mass: 0.16806326554809126
    friction: 0.8573681456179056
  grasp_force: 1.9228022862644136
  sensor_noise: 1.8269434620953555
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
    magnitude: 1.5323325914731445
    onset: 0.5
    duration: 1.6723924680073856
    rise: 0.32046687303372856
    off_axis_deg: 18.209958599002498
    tremor: 0.03298570247222059
  label: down
  faults: []
- name: octagonal_prism-down-13
  object:
    shape: octagonal_prism
    mass: 0.17501578786095146
    friction: 1.4234007166895237
  grasp_force: 2.1692509351974394
  sensor_noise: 0.8697002940593381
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
    magnitude: 1.0919741414107804
    onset: 0.5
    duration: 1.7360079767505634
    rise: 0.25200030202041346
    off_axis_deg: 3.794800426687166
    tremor: 0.07662146071761543
  label: down
  faults: []
- name: octagonal_prism-down-14
  object:
    shape: octagonal_prism
    mass: 0.4840775327151505
    friction: 0.8552329731839927
  grasp_force: 1.9525308377824917
  sensor_noise: 1.4779392633613067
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
    magnitude: 4.226194313642697
    onset: 0.5
    duration: 1.6133688501040175
    rise: 0.5588020132647329
    off_axis_deg: 17.10256655282234
    tremor: 0.033009758635129414
  label: down
  faults: []
- name: octagonal_prism-down-15
  object:
    shape: octagonal_prism
    mass: 0.21142894894923775
    friction: 0.6633508000095518
  grasp_force: 2.1074521984620604
  sensor_noise: 0.659733848825075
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
    magnitude: 2.301867933293263
    onset: 0.5
    duration: 1.3491220615942832
    rise: 0.5391593102507677
    off_axis_deg: 8.54759422295216
    tremor: 0.065376119459288
  label: down
  faults: []
- name: octagonal_prism-down-16
  object:
    shape: octagonal_prism
    mass: 0.4061946632824002
    friction: 0.7778526355100182
  grasp_force: 1.7152294803327814
  sensor_noise: 1.8872456299941143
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
    magnitude: 3.7838994305435847
    onset: 0.5
    duration: 1.7607732333054835
    rise: 0.6754706326262432
    off_axis_deg: 9.603178067401814
    tremor: 0.037025132053474345
  label: down
  faults: []
- name: octagonal_prism-down-17
  object:
    shape: octagonal_prism
    mass: 0.141325158581809
    friction: 0.7355887298367072
  grasp_force: 1.8061571220799975
  sensor_noise: 1.0185978421970825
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
    magnitude: 2.902187178737003
    onset: 0.5
    duration: 1.3618294955812773
    rise: 0.4798932370259729
    off_axis_deg: 8.345532470576526
    tremor: 0.008276418583191206
  label: down
  faults: []
- name: octagonal_prism-down-18
  object:
    shape: octagonal_prism
    mass: 0.07206975506007766
    friction: 0.6502140824343154
  grasp_force: 2.155972959308789
  sensor_noise: 0.7674980310100166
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
    magnitude: 3.7431807420374104
    onset: 0.5
    duration: 1.3342618990798891
    rise: 0.328038739913423
    off_axis_deg: 0.5451050710508687
    tremor: 0.040383811708549384
  label: down
  faults: []
- name: octagonal_prism-down-19
  object:
    shape: octagonal_prism
    mass: 0.20029126787807328
    friction: 1.127360887622805
  grasp_force: 2.1223588394084194
  sensor_noise: 0.8794103720296077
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
    magnitude: 2.1092260489772316
    onset: 0.5
    duration: 1.5580817646698901
    rise: 0.7194730039627923
    off_axis_deg: 14.386697286559588
    tremor: 0.06924766209528874
  label: down
  faults: []
- name: octagonal_prism-down-20
  object:
    shape: octagonal_prism
    mass: 0.4095803016040075
    friction: 0.5998516259715695
  grasp_force: 2.2148741293589627
  sensor_noise: 1.104530377517716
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
    magnitude: 1.6165140057401794
    onset: 0.5
    duration: 1.1168984936197814
    rise: 0.2090050989629173
    off_axis_deg: 5.709459329192111
    tremor: 0.05454939712679158
  label: down
  faults: []
- name: octagonal_prism-down-21
  object:
    shape: octagonal_prism
    mass: 0.47236366180507167
    friction: 0.7632853354342921
  grasp_force: 1.9636393755921016
  sensor_noise: 1.1158606720197646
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
    magnitude: 2.230932057737574
    onset: 0.5
    duration: 1.2401133306031638
    rise: 0.21430194056947108
    off_axis_deg: 10.936035602865138
    tremor: 0.06464625601840043
  label: down
  faults: []
- name: octagonal_prism-down-22
  object:
    shape: octagonal_prism
    mass: 0.3752458528563417
    friction: 1.3301714344834212
  grasp_force: 1.7040420412373316
  sensor_noise: 1.487808183545218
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
    magnitude: 2.256722987283433
    onset: 0.5
    duration: 1.9161883203925822
    rise: 0.7526649671641843
    off_axis_deg: 1.1276977602466776
    tremor: 0.06458850090799714
  label: down
  faults: []
- name: octagonal_prism-down-23
  object:
    shape: octagonal_prism
    mass: 0.2751621753690334
    friction: 0.7802048246545588
  grasp_force: 2.200515565413273
  sensor_noise: 1.5487782220638635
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
    magnitude: 3.0588304270797586
    onset: 0.5
    duration: 1.9867670729220142
    rise: 0.6354529855382096
    off_axis_deg: 17.10912500682818
    tremor: 0.023189489938392205
  label: down
  faults: []
- name: octagonal_prism-joint_grasp-0
  object:
    shape: octagonal_prism
    mass: 0.37089059084585935
    friction: 0.5379584192721164
  grasp_force: 2.1998828248771116
  sensor_noise: 1.78467923519869
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.20118535589848016
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08299383971489366
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-1
  object:
    shape: octagonal_prism
    mass: 0.20155841725150547
    friction: 1.3993393435943404
  grasp_force: 2.0159205250156034
  sensor_noise: 1.3839001201030556
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.32567374210172406
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.023318805063525794
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-2
  object:
    shape: octagonal_prism
    mass: 0.05900837564134449
    friction: 1.1110559653233483
  grasp_force: 2.066849720269501
  sensor_noise: 0.538152768021886
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.13386736909470406
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03227187947354151
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-3
  object:
    shape: octagonal_prism
    mass: 0.1054946204298973
    friction: 0.9620515913295833
  grasp_force: 2.0551846246670573
  sensor_noise: 0.7294476933488007
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.43006782497303464
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07037164821814086
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-4
  object:
    shape: octagonal_prism
    mass: 0.05201035170656765
    friction: 1.337808387171608
  grasp_force: 2.2525683377865184
  sensor_noise: 1.28389690562724
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.13860696185208618
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06848573760202158
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-5
  object:
    shape: octagonal_prism
    mass: 0.09541980317394613
    friction: 1.1495091952417757
  grasp_force: 2.0718360718586086
  sensor_noise: 1.2716907369926762
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22615613589222494
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08333106105298387
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-6
  object:
    shape: octagonal_prism
    mass: 0.34125830230873205
    friction: 1.2378298926357578
  grasp_force: 1.8454940550711612
  sensor_noise: 1.4046121573238535
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19977508615322473
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.030626047174837714
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-7
  object:
    shape: octagonal_prism
    mass: 0.10648447321732082
    friction: 0.8898541825526332
  grasp_force: 2.270142713886557
  sensor_noise: 0.6748308384816288
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17423328383292375
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03142842721523212
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-8
  object:
    shape: octagonal_prism
    mass: 0.31525716810485116
    friction: 0.8094533363719353
  grasp_force: 1.8928291613167936
  sensor_noise: 1.76252023197313
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.18698476454419233
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03552535110234588
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-9
  object:
    shape: octagonal_prism
    mass: 0.09858714286188264
    friction: 0.5961231697207696
  grasp_force: 2.047226782647691
  sensor_noise: 1.7163071340674487
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4006156736164328
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08841315055765948
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-10
  object:
    shape: octagonal_prism
    mass: 0.2503868155983141
    friction: 1.0701363225697351
  grasp_force: 1.7929863891540705
  sensor_noise: 1.6760387597390538
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.11356154456655668
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04905969878524996
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-11
  object:
    shape: octagonal_prism
    mass: 0.1659530137836213
    friction: 1.3172900784219181
  grasp_force: 1.7566430643999817
  sensor_noise: 1.346109432792509
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.47806166338718015
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0935935280698677
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-12
  object:
    shape: octagonal_prism
    mass: 0.4868096482557418
    friction: 1.2630492945529963
  grasp_force: 1.9676318106106803
  sensor_noise: 1.7328895995671907
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2429315490652676
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.079031289279543
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-13
  object:
    shape: octagonal_prism
    mass: 0.37580258024809393
    friction: 0.9792984034699634
  grasp_force: 1.867687055232079
  sensor_noise: 1.9968052742944926
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.20105841033293778
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04939875359910968
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-14
  object:
    shape: octagonal_prism
    mass: 0.11598420030815274
    friction: 1.4934139921087308
  grasp_force: 1.760556910651929
  sensor_noise: 1.8593756009173097
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3575973579081855
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.040690696932181705
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-15
  object:
    shape: octagonal_prism
    mass: 0.3624413330818777
    friction: 1.2820132352207447
  grasp_force: 2.1374335709946326
  sensor_noise: 0.6817842448942636
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.10691265161929638
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09510300622214243
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-16
  object:
    shape: octagonal_prism
    mass: 0.19917944294668166
    friction: 1.3992825139722518
  grasp_force: 1.864605732574313
  sensor_noise: 1.422880202570364
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19099560467420293
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07795902529815198
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-17
  object:
    shape: octagonal_prism
    mass: 0.18475673937733478
    friction: 1.4644563381372238
  grasp_force: 1.8979921540307316
  sensor_noise: 1.8060593016182098
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2636710980529329
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07602627413896036
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-18
  object:
    shape: octagonal_prism
    mass: 0.09014655897645224
    friction: 0.8760871812647381
  grasp_force: 2.2152481288938155
  sensor_noise: 1.501306388926404
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.31529039989534335
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0523988926574319
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-19
  object:
    shape: octagonal_prism
    mass: 0.3675125434872221
    friction: 0.8934444460655461
  grasp_force: 1.875986749060779
  sensor_noise: 0.6084708543118322
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24005384313796707
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03413787404859464
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-20
  object:
    shape: octagonal_prism
    mass: 0.07644224550182924
    friction: 1.2727123724880753
  grasp_force: 1.9572214586283863
  sensor_noise: 1.0122406295995068
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.199678637681903
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.021583212014457287
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-21
  object:
    shape: octagonal_prism
    mass: 0.3293333729547758
    friction: 0.6634501873641688
  grasp_force: 2.132102161142649
  sensor_noise: 1.027000674568409
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1111132180329399
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06657448051862051
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-22
  object:
    shape: octagonal_prism
    mass: 0.1263162063029566
    friction: 1.0975752890134283
  grasp_force: 1.9300544013339416
  sensor_noise: 1.8584391687499955
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4361403967602936
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05990511979290035
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-23
  object:
    shape: octagonal_prism
    mass: 0.4370202964876786
    friction: 1.255493495806821
  grasp_force: 1.920613838882347
  sensor_noise: 1.0178447833527189
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3172286412855978
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08577822224417343
  label: joint_grasp
  faults: []
- name: octagonal_prism-twist-0
  object:
    shape: octagonal_prism
    mass: 0.14821152280786312
    friction: 0.935336423914691
  grasp_force: 2.1664540077523076
  sensor_noise: 1.1323607045132182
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
    magnitude: 0.012246043806170264
    onset: 0.5
    duration: 1.6596824670822505
    rise: 0.5400844148895405
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-1
  object:
    shape: octagonal_prism
    mass: 0.4424531148180035
    friction: 0.7277841584445287
  grasp_force: 1.7086566186269172
  sensor_noise: 1.1430662544553598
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
    magnitude: 0.03856671457190371
    onset: 0.5
    duration: 1.3428491757209708
    rise: 0.3159928600946957
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-2
  object:
    shape: octagonal_prism
    mass: 0.47171523948026284
    friction: 1.0845154348647692
  grasp_force: 2.1139319059025308
  sensor_noise: 1.6734764747962427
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
    magnitude: 0.01864217135060057
    onset: 0.5
    duration: 1.3998821297151638
    rise: 0.33900831904902196
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-3
  object:
    shape: octagonal_prism
    mass: 0.305862154752871
    friction: 0.7309712843962172
  grasp_force: 1.8275625784601752
  sensor_noise: 1.8492649686023377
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
    magnitude: 0.010243428660987756
    onset: 0.5
    duration: 0.8980418881242089
    rise: 0.20442203170008344
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-4
  object:
    shape: octagonal_prism
    mass: 0.23311587859217325
    friction: 0.6319868371335022
  grasp_force: 1.8249791424024773
  sensor_noise: 0.9703343332488038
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
    magnitude: 0.020072267727879105
    onset: 0.5
    duration: 1.0586983730861903
    rise: 0.22682759112467774
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-5
  object:
    shape: octagonal_prism
    mass: 0.31901626494671287
    friction: 1.1928250498517396
  grasp_force: 2.1528845641125143
  sensor_noise: 0.6750312723478373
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
    magnitude: 0.03548179979610253
    onset: 0.5
    duration: 0.9602303754939343
    rise: 0.323937502497551
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-6
  object:
    shape: octagonal_prism
    mass: 0.12012368386582678
    friction: 1.082688331395127
  grasp_force: 1.7611798984169458
  sensor_noise: 1.7403119572442938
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
    magnitude: 0.032925174838239264
    onset: 0.5
    duration: 1.4292422179983413
    rise: 0.34082401547026353
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-7
  object:
    shape: octagonal_prism
    mass: 0.12905636817925376
    friction: 0.5717795825974723
  grasp_force: 2.076083624996211
  sensor_noise: 0.8810326619318651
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
    magnitude: 0.026581554237174038
    onset: 0.5
    duration: 1.6303963475603478
    rise: 0.5146788814730051
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-8
  object:
    shape: octagonal_prism
    mass: 0.19472160665977656
    friction: 1.3333729300142712
  grasp_force: 2.2476628036619313
  sensor_noise: 0.8660915651996011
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
    magnitude: 0.02772481463910425
    onset: 0.5
    duration: 1.119425207000644
    rise: 0.5065794127525671
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-9
  object:
    shape: octagonal_prism
    mass: 0.11906105721711764
    friction: 1.2704793896437838
  grasp_force: 1.7140220747183523
  sensor_noise: 1.476672256430289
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
    magnitude: 0.01196175818218329
    onset: 0.5
    duration: 0.9200988310681779
    rise: 0.29020322728456077
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-10
  object:
    shape: octagonal_prism
    mass: 0.3262989994979634
    friction: 1.2352348218606404
  grasp_force: 1.7837740210455426
  sensor_noise: 1.4191281393450725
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
    magnitude: 0.03509119289812174
    onset: 0.5
    duration: 1.3724476484496968
    rise: 0.230293547001181
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-11
  object:
    shape: octagonal_prism
    mass: 0.4493381559112724
    friction: 1.2224306122590791
  grasp_force: 2.257191972939901
  sensor_noise: 1.1815207163654076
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
    magnitude: 0.028247097702061436
    onset: 0.5
    duration: 1.2416354973672274
    rise: 0.38467876047973204
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-12
  object:
    shape: octagonal_prism
    mass: 0.4788248956786781
    friction: 0.5675156376474719
  grasp_force: 1.973420312023808
  sensor_noise: 1.2130499236571952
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
    magnitude: 0.02639488011854549
    onset: 0.5
    duration: 1.1023004468121518
    rise: 0.2327032672852497
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-13
  object:
    shape: octagonal_prism
    mass: 0.34963752636038625
    friction: 0.5390980179666972
  grasp_force: 1.8576337868460508
  sensor_noise: 1.8844026773043001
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
    magnitude: 0.033386541504451445
    onset: 0.5
    duration: 1.1094617887296139
    rise: 0.3163542938450779
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-14
  object:
    shape: octagonal_prism
    mass: 0.3131360402045848
    friction: 1.2174769864907522
  grasp_force: 2.243612835435392
  sensor_noise: 1.107815710702657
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
    magnitude: 0.03998537226359736
    onset: 0.5
    duration: 0.9198737001516688
    rise: 0.27259822150050816
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-15
  object:
    shape: octagonal_prism
    mass: 0.0960779766613405
    friction: 0.7625263284308522
  grasp_force: 2.1383915005558234
  sensor_noise: 1.26052449151615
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
    magnitude: 0.016690509542726877
    onset: 0.5
    duration: 1.1872044795934336
    rise: 0.31549658188140023
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-16
  object:
    shape: octagonal_prism
    mass: 0.41476282023340855
    friction: 1.4696306648125668
  grasp_force: 2.144633073877923
  sensor_noise: 1.1050429124624468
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
    magnitude: 0.013440355969114682
    onset: 0.5
    duration: 0.9896365763278587
    rise: 0.2581534084622092
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-17
  object:
    shape: octagonal_prism
    mass: 0.481083227508671
    friction: 0.8379516611607815
  grasp_force: 2.1741035057113303
  sensor_noise: 1.8423017555052625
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
    magnitude: 0.03947030991252211
    onset: 0.5
    duration: 0.9884288555934366
    rise: 0.3176199761094231
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-18
  object:
    shape: octagonal_prism
    mass: 0.365936832038176
    friction: 0.9216509956519506
  grasp_force: 1.749871287065276
  sensor_noise: 1.9885951987555217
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
    magnitude: 0.018659357885702124
    onset: 0.5
    duration: 1.154314980616118
    rise: 0.30531298370460774
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-19
  object:
    shape: octagonal_prism
    mass: 0.29427094295186634
    friction: 1.0632597963676789
  grasp_force: 1.826017452361476
  sensor_noise: 1.4752032490056415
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
    magnitude: 0.019552928694357326
    onset: 0.5
    duration: 1.1819723580066597
    rise: 0.22180128061386759
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-20
  object:
    shape: octagonal_prism
    mass: 0.17559132252839682
    friction: 0.6404032235196421
  grasp_force: 2.0621618805594024
  sensor_noise: 1.167446215092618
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
    magnitude: 0.013120917664656756
    onset: 0.5
    duration: 1.1015423471112653
    rise: 0.4063136043475805
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-21
  object:
    shape: octagonal_prism
    mass: 0.3988280702376506
    friction: 1.0859438770397731
  grasp_force: 2.005133808488353
  sensor_noise: 1.3450687546659568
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
    magnitude: 0.01146851338573853
    onset: 0.5
    duration: 1.4622063943244794
    rise: 0.5106096359227499
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-22
  object:
    shape: octagonal_prism
    mass: 0.33148561813649535
    friction: 0.9218235192208252
  grasp_force: 2.2809072296483848
  sensor_noise: 0.6818618382353372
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
    magnitude: 0.03729607173497589
    onset: 0.5
    duration: 1.2004824203933198
    rise: 0.2928472590530404
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-23
  object:
    shape: octagonal_prism
    mass: 0.2663530724935111
    friction: 1.41380872221673
  grasp_force: 2.183927020447041
  sensor_noise: 0.789793729142226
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
    magnitude: 0.028786959697344204
    onset: 0.5
    duration: 1.0745355437542776
    rise: 0.37233315968109293
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-bump-0
  object:
    shape: octagonal_prism
    mass: 0.1579120264224958
    friction: 1.0015472369824203
  grasp_force: 1.9714223805366353
  sensor_noise: 1.8152426140833635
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
    magnitude: 6.781081650797503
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
    mass: 0.15230817771820399
    friction: 0.6298510798555671
  grasp_force: 2.2186293021909225
  sensor_noise: 1.3670700911729745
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
    magnitude: 8.396250969248358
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
    mass: 0.2691847806562094
    friction: 0.8072932760012197
  grasp_force: 1.9579240455620543
  sensor_noise: 0.6466676448236833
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
    magnitude: 5.120391151045311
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
    mass: 0.4308188455467212
    friction: 0.7710448799198424
  grasp_force: 2.2013709756910553
  sensor_noise: 0.6815065054778766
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
    magnitude: 4.209612464779163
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
    mass: 0.37230314768879447
    friction: 1.4374822439031596
  grasp_force: 2.12728999338001
  sensor_noise: 0.6412956940054159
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
    magnitude: 4.348053010495823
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
    mass: 0.08110868920779975
    friction: 1.2703144607899648
  grasp_force: 2.1360192739274684
  sensor_noise: 0.7042347332302743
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
    magnitude: 3.063447166422409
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
    mass: 0.1354881006180194
    friction: 1.2901212418903203
  grasp_force: 2.0116951776672525
  sensor_noise: 0.6858522150698807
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
    magnitude: 7.132536021154499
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
    mass: 0.13901991896671093
    friction: 1.1800273094310296
  grasp_force: 2.2749270962640065
  sensor_noise: 0.5648338866006914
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
    magnitude: 4.073143174551772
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
    mass: 0.3068792318094684
    friction: 0.8785190445470962
  grasp_force: 2.062743555390699
  sensor_noise: 1.119951113022901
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
    magnitude: 7.880375024212389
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
    mass: 0.4580392333344048
    friction: 0.6214283578172076
  grasp_force: 2.276695049631833
  sensor_noise: 1.5628335561722697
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
    magnitude: 9.040662038932771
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
    mass: 0.07598718346718618
    friction: 1.419135246092126
  grasp_force: 2.138527367594238
  sensor_noise: 1.8940270392862777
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
    magnitude: 4.162420458635452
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
    mass: 0.14809774034793713
    friction: 0.7442739708374694
  grasp_force: 1.7432382822677785
  sensor_noise: 1.9889432007545227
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
    magnitude: 7.710672950567693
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
    mass: 0.3519946320308611
    friction: 0.6106676263687385
  grasp_force: 2.123011342691522
  sensor_noise: 0.834347806850771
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
    magnitude: 6.020648465890111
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
    mass: 0.4628535344532195
    friction: 0.5606865841426294
  grasp_force: 1.955801815041444
  sensor_noise: 1.4125029810388705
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
    magnitude: 5.05208798714877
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
    mass: 0.4390772430062566
    friction: 0.7795740682485696
  grasp_force: 1.7125351401053905
  sensor_noise: 0.5878767412237971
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
    magnitude: 3.120978627271878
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
    mass: 0.4828996651124519
    friction: 1.4391312025228133
  grasp_force: 1.8109414611399217
  sensor_noise: 1.19009205059625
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
    magnitude: 9.930903024319818
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-16
  object:
    shape: octagonal_prism
    mass: 0.2963424780419477
    friction: 0.7017045258616857
  grasp_force: 1.9449764209683953
  sensor_noise: 1.5991608796914347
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
    magnitude: 6.273278502827485
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-17
  object:
    shape: octagonal_prism
    mass: 0.43771888085874
    friction: 1.3943875385627091
  grasp_force: 2.1674497666933688
  sensor_noise: 0.7124266681779721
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
    magnitude: 6.422480599315387
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-18
  object:
    shape: octagonal_prism
    mass: 0.14077537189557376
    friction: 1.3856987981854978
  grasp_force: 2.257250422943848
  sensor_noise: 1.718825674559196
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
    magnitude: 9.850187548891435
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-19
  object:
    shape: octagonal_prism
    mass: 0.4189737808730691
    friction: 0.6872456668404758
  grasp_force: 2.1789982383681017
  sensor_noise: 0.8060302835314378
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
    magnitude: 8.446756935171344
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-20
  object:
    shape: octagonal_prism
    mass: 0.2195043579081643
    friction: 1.0303477899073314
  grasp_force: 2.29022850376386
  sensor_noise: 0.60563899692552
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
    magnitude: 5.992987995887613
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-21
  object:
    shape: octagonal_prism
    mass: 0.22825848785060604
    friction: 0.7567026459600831
  grasp_force: 1.7881798132508144
  sensor_noise: 1.312221106993987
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
    magnitude: 4.894396285981713
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-22
  object:
    shape: octagonal_prism
    mass: 0.3972483991545475
    friction: 1.497716268039371
  grasp_force: 1.928073459483247
  sensor_noise: 0.6396927683983281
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
    magnitude: 4.293410715920336
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-23
  object:
    shape: octagonal_prism
    mass: 0.4861111041959271
    friction: 1.3009176039406216
  grasp_force: 1.7605452514675743
  sensor_noise: 0.663285629431045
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
    magnitude: 6.616727642048579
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
    mass: 0.27961475859297913
    friction: 0.5087830440413533
  grasp_force: 2.156794375439719
  sensor_noise: 1.196177018190526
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
    magnitude: 7.668554393322943
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.206099476834979
    tremor: 0.014080424239726731
    rate: 3.82082951740726
  label: back
  faults: []
- name: octagonal_prism-insist-1
  object:
    shape: octagonal_prism
    mass: 0.49902122029120116
    friction: 0.5871273126151259
  grasp_force: 1.7554623771950175
  sensor_noise: 1.7796096224454523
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
    magnitude: 7.921975626275444
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.85352172758067
    tremor: 0.0026799374286003187
    rate: 6.304874732324719
  label: back
  faults: []
- name: octagonal_prism-insist-2
  object:
    shape: octagonal_prism
    mass: 0.17776769121454772
    friction: 0.9577881550037536
  grasp_force: 1.701371355381239
  sensor_noise: 1.9697137360352004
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
    magnitude: 7.031502394796834
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.89103760100384
    tremor: 0.027365756099032863
    rate: 5.69757654673267
  label: back
  faults: []
- name: octagonal_prism-insist-3
  object:
    shape: octagonal_prism
    mass: 0.4871639332013148
    friction: 0.9916220260919341
  grasp_force: 2.1563755162841636
  sensor_noise: 1.6145589537172944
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
    magnitude: 4.613667998029003
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.06470100660908
    tremor: 0.025938729872669618
    rate: 2.106393163394733
  label: back
  faults: []
- name: octagonal_prism-insist-4
  object:
    shape: octagonal_prism
    mass: 0.2620382616318281
    friction: 1.4698617804791994
  grasp_force: 2.2798216455294735
  sensor_noise: 0.6919009998129435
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
    magnitude: 6.5532829956144525
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.830537962598068
    tremor: 0.011280822453349257
    rate: 9.52054746334122
  label: back
  faults: []
- name: octagonal_prism-insist-5
  object:
    shape: octagonal_prism
    mass: 0.06376665843308192
    friction: 0.5444496862778192
  grasp_force: 1.7649888958948166
  sensor_noise: 1.5855609760506066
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
    magnitude: 7.250456803616144
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.5644610838162
    tremor: 0.05980580397025897
    rate: 4.105976391662004
  label: back
  faults: []
- name: octagonal_prism-insist-6
  object:
    shape: octagonal_prism
    mass: 0.4415301998173864
    friction: 1.1768897529892002
  grasp_force: 1.8062860921157502
  sensor_noise: 1.0978207410680776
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
    magnitude: 5.375810008174668
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.0043542634390246
    tremor: 0.06089531758296498
    rate: 4.970244688500672
  label: back
  faults: []
- name: octagonal_prism-insist-7
  object:
    shape: octagonal_prism
    mass: 0.15427860893204587
    friction: 0.7511556328706737
  grasp_force: 2.076179202464112
  sensor_noise: 1.3691984117775566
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
    magnitude: 5.234532477996368
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.366313137683974
    tremor: 0.033735931210022184
    rate: 6.8865457150438605
  label: back
  faults: []
- name: octagonal_prism-insist-8
  object:
    shape: octagonal_prism
    mass: 0.4897015004993943
    friction: 0.928681569238261
  grasp_force: 1.955111897819738
  sensor_noise: 1.166182523005875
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
    magnitude: 4.942389729771264
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.673564629823297
    tremor: 0.07755301253666938
    rate: 2.482285627775079
  label: back
  faults: []
- name: octagonal_prism-insist-9
  object:
    shape: octagonal_prism
    mass: 0.4846532855195341
    friction: 1.4855610789672964
  grasp_force: 1.8419307025436353
  sensor_noise: 1.8807503482639134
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
    magnitude: 6.648078997882333
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.026055255285087
    tremor: 0.019297672059325234
    rate: 4.420651105817421
  label: back
  faults: []
- name: octagonal_prism-insist-10
  object:
    shape: octagonal_prism
    mass: 0.48179938568954833
    friction: 1.2486987926804471
  grasp_force: 1.948677138039883
  sensor_noise: 1.9893975313199919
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
    magnitude: 6.4581812885190235
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.219041435067385
    tremor: 0.0615947760163845
    rate: 4.858024769767654
  label: back
  faults: []
- name: octagonal_prism-insist-11
  object:
    shape: octagonal_prism
    mass: 0.3836871875098394
    friction: 0.9613231884948394
  grasp_force: 1.824602629216414
  sensor_noise: 0.9298125659182129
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
    magnitude: 4.2556274298840595
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.65677718342592
    tremor: 0.025316375251321778
    rate: 9.176061367191263
  label: back
  faults: []
- name: octagonal_prism-insist-12
  object:
    shape: octagonal_prism
    mass: 0.32780494484412115
    friction: 0.7668989640564895
  grasp_force: 2.220214627959912
  sensor_noise: 0.9790430222220331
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
    magnitude: 5.516407171366593
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.14662653203052
    tremor: 0.04746536454671556
    rate: 4.324064755343015
  label: back
  faults: []
- name: octagonal_prism-insist-13
  object:
    shape: octagonal_prism
    mass: 0.1676741968799258
    friction: 0.9617278190622427
  grasp_force: 2.051999560517088
  sensor_noise: 0.723590513824877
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
    magnitude: 7.321376688826009
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.0849515428171852
    tremor: 0.0028924060778225515
    rate: 9.464791459863154
  label: back
  faults: []
- name: octagonal_prism-insist-14
  object:
    shape: octagonal_prism
    mass: 0.42003482508315637
    friction: 1.0571247582696985
  grasp_force: 2.1891572032875866
  sensor_noise: 0.7620686424506995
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
    magnitude: 5.743730269852425
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.1599114607242798
    tremor: 0.06487084689292859
    rate: 2.3040932287216274
  label: back
  faults: []
- name: octagonal_prism-insist-15
  object:
    shape: octagonal_prism
    mass: 0.28771219972502277
    friction: 0.574391561953354
  grasp_force: 2.2266415882725155
  sensor_noise: 0.587693202090116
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
    magnitude: 4.645240621434432
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.452297454653346
    tremor: 0.054159696668186326
    rate: 8.871370967636171
  label: back
  faults: []
- name: octagonal_prism-insist-16
  object:
    shape: octagonal_prism
    mass: 0.3489710398767887
    friction: 1.2188902506863684
  grasp_force: 1.7097038495571302
  sensor_noise: 0.9279885090357816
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
    magnitude: 7.041378295755283
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.133667226086565
    tremor: 0.0002286867598550124
    rate: 6.7244968883639205
  label: back
  faults: []
- name: octagonal_prism-insist-17
  object:
    shape: octagonal_prism
    mass: 0.4162364160485353
    friction: 1.0055892910110173
  grasp_force: 2.0592800336635353
  sensor_noise: 1.662749894825479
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
    magnitude: 6.165717436099888
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.5202334141550224
    tremor: 0.057161709661438666
    rate: 5.708684438950621
  label: back
  faults: []
- name: octagonal_prism-insist-18
  object:
    shape: octagonal_prism
    mass: 0.4427166739078474
    friction: 0.9528910893916583
  grasp_force: 1.9522661148725908
  sensor_noise: 0.5637870635197183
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
    magnitude: 6.903348758278886
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.124507059477386
    tremor: 0.06673356815486564
    rate: 2.1686064482048932
  label: back
  faults: []
- name: octagonal_prism-insist-19
  object:
    shape: octagonal_prism
    mass: 0.12804154291952546
    friction: 1.211908223706517
  grasp_force: 2.26277427859763
  sensor_noise: 1.4116950020551187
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
    magnitude: 5.977464596163267
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.3420745197436887
    tremor: 0.06803704428316168
    rate: 3.3657892003845227
  label: back
  faults: []
- name: octagonal_prism-insist-20
  object:
    shape: octagonal_prism
    mass: 0.15551700629215917
    friction: 1.445991635341415
  grasp_force: 2.105321020345643
  sensor_noise: 1.6453507768702478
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
    magnitude: 6.086165139310229
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.294590571867719
    tremor: 0.008119273962276692
    rate: 3.315085001906522
  label: back
  faults: []
- name: octagonal_prism-insist-21
  object:
    shape: octagonal_prism
    mass: 0.4305570976248039
    friction: 0.6826270412135833
  grasp_force: 1.7217237008176154
  sensor_noise: 1.0046607044166174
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
    magnitude: 6.814771911293682
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.182267954715746
    tremor: 0.02962253129409574
    rate: 7.020182762673542
  label: back
  faults: []
- name: octagonal_prism-insist-22
  object:
    shape: octagonal_prism
    mass: 0.474215623179869
    friction: 0.7845297065720466
  grasp_force: 1.8703777071901926
  sensor_noise: 1.118654615500872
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
    magnitude: 4.529297553317161
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.279369405824752
    tremor: 0.07113338725346524
    rate: 8.80961396814516
  label: back
  faults: []
- name: octagonal_prism-insist-23
  object:
    shape: octagonal_prism
    mass: 0.13034138293656278
    friction: 1.1594294678883177
  grasp_force: 2.1844695144515427
  sensor_noise: 1.570959327555633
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
    magnitude: 5.67217920157403
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.027127283135403
    tremor: 0.03444928298235052
    rate: 5.933307332191229
  label: back
  faults: []
- name: octagonal_prism-approach-0
  object:
    shape: octagonal_prism
    mass: 0.20775632371315372
    friction: 0.7213042927729084
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0046537822643573
    displacement:
    - 0.1033581421571708
    - 0.35911800797167304
    - 0.3124373170610535
    turn_deg:
    - -6.905075821838091
    - -9.022160266220572
    - -68.8558455421682
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.10444219030453
    onset: 2.2320767357733917
    duration: 1.936247116952786
    rise: 0.7710804612714897
    off_axis_deg: 19.31872035712724
    tremor: 0.046058371091757325
  label: approach
  faults: []
- name: octagonal_prism-approach-1
  object:
    shape: octagonal_prism
    mass: 0.13135363639089853
    friction: 0.675638259080387
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9355888057279032
    displacement:
    - -0.1387028905305261
    - -0.2000747692221301
    - 0.15352965473317373
    turn_deg:
    - -1.713623579963561
    - 0.6088062753994316
    - -72.4551254596862
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.240206173166021
    duration: 1.6065041166129248
    rise: 0.3149712095840633
    off_axis_deg: 6.660561377669339
    tremor: 0.0781125887374263
  label: approach
  faults: []
- name: octagonal_prism-approach-2
  object:
    shape: octagonal_prism
    mass: 0.2777628412986772
    friction: 0.7910428395692142
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7489486614747087
    displacement:
    - -0.3167123051534925
    - 0.04538029095566942
    - 0.046437384020660374
    turn_deg:
    - -5.210039794327941
    - -16.51723375190213
    - 50.93534460875014
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.447009672202047
    onset: 1.9270888940949056
    duration: 1.0476262795045777
    rise: 0.20789038919524191
    off_axis_deg: 15.290736100435584
    tremor: 0.03318755355651046
  label: approach
  faults: []
- name: octagonal_prism-approach-3
  object:
    shape: octagonal_prism
    mass: 0.3226459288309166
    friction: 1.053024198346564
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0671202074831252
    displacement:
    - 0.11052785591213019
    - 0.16946828434044175
    - -0.3654091425394034
    turn_deg:
    - -11.11856787274816
    - 21.48922872314918
    - -53.084430848139945
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9521880705189107
    onset: 2.3880448676571175
    duration: 1.9123417084117598
    rise: 0.4759631444693671
    off_axis_deg: 16.516585740193335
    tremor: 0.010245261231853943
  label: approach
  faults: []
- name: octagonal_prism-approach-4
  object:
    shape: octagonal_prism
    mass: 0.05763497843307027
    friction: 0.6222333880489342
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0868653513717836
    displacement:
    - -0.029368944829635597
    - 0.01972961596488457
    - -0.4878954257519966
    turn_deg:
    - -4.370916814580384
    - -2.1902674795097723
    - 23.563438498148415
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.508173274283762
    onset: 2.413846174843368
    duration: 1.589019937016687
    rise: 0.3002913835795387
    off_axis_deg: 16.786933910936956
    tremor: 0.04642017071451636
  label: approach
  faults: []
- name: octagonal_prism-approach-5
  object:
    shape: octagonal_prism
    mass: 0.1360916283876111
    friction: 1.2378480113598167
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9455712823860934
    displacement:
    - 0.12679116172489466
    - 0.3972075630020146
    - -0.038798434926030675
    turn_deg:
    - -6.293407173960489
    - -5.591777461040363
    - -6.639584849443068
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.324726248201727
    duration: 1.6604989351204629
    rise: 0.6647179618197507
    off_axis_deg: 17.386773454331948
    tremor: 0.031223719549803023
  label: approach
  faults: []
- name: octagonal_prism-approach-6
  object:
    shape: octagonal_prism
    mass: 0.2082762778196834
    friction: 1.017882648460082
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8488098181079992
    displacement:
    - 0.3062481364745199
    - -0.05634812198346294
    - -0.11278829343925975
    turn_deg:
    - 7.655083544021633
    - 3.8386194631698096
    - 80.90043294958167
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.9518045483804225
    duration: 2.105413954625475
    rise: 0.6491414722539379
    off_axis_deg: 18.200832929387232
    tremor: 0.0016673117377382775
  label: approach
  faults: []
- name: octagonal_prism-approach-7
  object:
    shape: octagonal_prism
    mass: 0.12305872499042075
    friction: 0.8970251746265285
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0247056500599971
    displacement:
    - -0.5031661791723782
    - 0.18437239212718293
    - -0.19732775197852045
    turn_deg:
    - 24.63997633955068
    - 11.858690366330183
    - 13.042149305216597
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.472111208763698
    onset: 2.2398968994935613
    duration: 1.5420999450240553
    rise: 0.4198025218411902
    off_axis_deg: 12.672534758704177
    tremor: 0.007634534448175945
  label: approach
  faults: []
- name: octagonal_prism-approach-8
  object:
    shape: octagonal_prism
    mass: 0.31531043382949525
    friction: 1.1178840059805903
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9759051002123635
    displacement:
    - -0.0893812612172304
    - 0.5365955542049564
    - 0.06473771131222437
    turn_deg:
    - 25.53657710944975
    - 0.16110093008444756
    - 89.74366915519317
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1082856273373753
    onset: 2.16842036654133
    duration: 1.757452778784805
    rise: 0.6031996943361397
    off_axis_deg: 4.6210395001367495
    tremor: 0.028928012578650915
  label: approach
  faults: []
- name: octagonal_prism-approach-9
  object:
    shape: octagonal_prism
    mass: 0.3413253783618861
    friction: 0.6138213355069027
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8037049143720228
    displacement:
    - -0.2014630260742634
    - -0.13361358807011048
    - -0.13844449203528691
    turn_deg:
    - -0.01961821342240036
    - -0.586656708573457
    - 76.90650765255239
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9708596657278994
    onset: 1.6867769198752542
    duration: 1.849056887425543
    rise: 0.7368867262394068
    off_axis_deg: 18.88554106384968
    tremor: 0.005873546871451155
  label: approach
  faults: []
- name: octagonal_prism-approach-10
  object:
    shape: octagonal_prism
    mass: 0.2666598457563201
    friction: 1.2668699792885645
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7485675026514191
    displacement:
    - 0.33737523431944694
    - 0.1311124533036483
    - -0.020073515663706333
    turn_deg:
    - -4.8094397825937865
    - -9.818234967220477
    - 57.2199707848886
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.805753067100811
    onset: 1.4169956196326217
    duration: 1.4775643648907166
    rise: 0.3032450030090356
    off_axis_deg: 18.20852755910222
    tremor: 0.06776890151607554
  label: approach
  faults: []
- name: octagonal_prism-approach-11
  object:
    shape: octagonal_prism
    mass: 0.1934894584440961
    friction: 1.2850028664493927
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2210865278196639
    displacement:
    - -0.37440132954721284
    - -0.27721665522381855
    - -0.10726033896831981
    turn_deg:
    - 13.410490346699174
    - 23.354725584396615
    - -15.565791935416712
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7684304953394534
    onset: 2.6602976355427104
    duration: 1.3452343700944334
    rise: 0.45553390527801163
    off_axis_deg: 16.23490972291895
    tremor: 0.06966906953712765
  label: approach
  faults: []
- name: octagonal_prism-approach-12
  object:
    shape: octagonal_prism
    mass: 0.1528253601823595
    friction: 1.2561218905875164
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0058349523188377
    displacement:
    - 0.0006535754837769835
    - -0.3636291391003462
    - -0.07386159920742423
    turn_deg:
    - 2.10702477753458
    - 1.9439979447285383
    - 11.126422002849196
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5485632900711566
    onset: 2.0205774361987627
    duration: 1.671988051500993
    rise: 0.4791152662701295
    off_axis_deg: 13.437034564303666
    tremor: 0.06656446166346883
  label: approach
  faults: []
- name: octagonal_prism-approach-13
  object:
    shape: octagonal_prism
    mass: 0.44559976014188696
    friction: 1.4530778626631506
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0439790059063232
    displacement:
    - 0.1192562035185818
    - -0.2485567586500057
    - 0.3795708710698904
    turn_deg:
    - -18.009748560862864
    - 10.217960408129189
    - -24.09665997002294
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.2111386646970868
    onset: 2.468785912623393
    duration: 1.9073995683598755
    rise: 0.5197561688036028
    off_axis_deg: 1.9885742775128068
    tremor: 0.02699033768508346
  label: approach
  faults: []
- name: octagonal_prism-approach-14
  object:
    shape: octagonal_prism
    mass: 0.18787048789039745
    friction: 1.4811474101038615
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6802519790797723
    displacement:
    - -0.18052069053267802
    - -0.13377897131526822
    - -0.14320582344959187
    turn_deg:
    - 1.577418318559797
    - 2.814144099711587
    - -29.521098030228245
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.7963371308517668
    duration: 1.1411906154021574
    rise: 0.28820000628385223
    off_axis_deg: 9.212072210761876
    tremor: 0.015907217193462032
  label: approach
  faults: []
- name: octagonal_prism-approach-15
  object:
    shape: octagonal_prism
    mass: 0.24232632746838856
    friction: 1.2689761238483732
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1433585639867392
    displacement:
    - -0.2896027211143638
    - 0.2816042888697935
    - 0.02587066329664922
    turn_deg:
    - 18.410893551841163
    - 3.435272468244769
    - 16.037224548299093
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5285622554920977
    onset: 2.268124459955196
    duration: 1.6320462971954215
    rise: 0.3379081849750914
    off_axis_deg: 9.988962900669504
    tremor: 0.0794231023254732
  label: approach
  faults: []
- name: octagonal_prism-approach-16
  object:
    shape: octagonal_prism
    mass: 0.21997724236379262
    friction: 1.2416936927494535
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9625756765150061
    displacement:
    - -0.016706996062196416
    - -0.31009270812831075
    - -0.14112868620413113
    turn_deg:
    - -0.5588033334003965
    - 0.44479557726363067
    - 63.231663895094016
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6999332215095344
    duration: 1.6711657331418885
    rise: 0.6833521531601794
    off_axis_deg: 18.680024087351462
    tremor: 0.008846342759161878
  label: approach
  faults: []
- name: octagonal_prism-approach-17
  object:
    shape: octagonal_prism
    mass: 0.2452388494396487
    friction: 0.9707943572518469
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9692795574341887
    displacement:
    - 0.3200205288971472
    - 0.1755417029952399
    - 0.03431571590988023
    turn_deg:
    - -20.8246064740914
    - 2.1983040475898004
    - -51.263186999593394
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6358958647444264
    onset: 1.9858277216938114
    duration: 1.6916277936052997
    rise: 0.38069934454447996
    off_axis_deg: 13.498046335225947
    tremor: 0.028126577581461892
  label: approach
  faults: []
- name: octagonal_prism-approach-18
  object:
    shape: octagonal_prism
    mass: 0.47323586467465023
    friction: 0.6726502350045975
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8259311510028277
    displacement:
    - 0.03396547544341819
    - 0.21059492159773016
    - 0.2774106930300309
    turn_deg:
    - -18.12776112868142
    - 12.826913548525393
    - 77.25689705443801
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.150979143074678
    onset: 1.858068943673929
    duration: 1.1066526430732817
    rise: 0.26412813554101744
    off_axis_deg: 3.8186609893886114
    tremor: 0.0692727699364233
  label: approach
  faults: []
- name: octagonal_prism-approach-19
  object:
    shape: octagonal_prism
    mass: 0.11239538875460806
    friction: 0.6653591370659807
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2376703667956264
    displacement:
    - -0.055540815128067536
    - 0.5658726738059391
    - 0.11506331879797832
    turn_deg:
    - 0.18658223368196925
    - 0.18248940809794106
    - 3.8433916536219925
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.0253010266760043
    duration: 1.829805352435215
    rise: 0.6096960366391271
    off_axis_deg: 10.893537400242181
    tremor: 0.06604098246582311
  label: approach
  faults: []
- name: octagonal_prism-approach-20
  object:
    shape: octagonal_prism
    mass: 0.2149540840487809
    friction: 0.7164597491986768
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0808145894857977
    displacement:
    - -0.12428565357967744
    - -0.538057629225967
    - 0.08830203134610977
    turn_deg:
    - 14.894271663781756
    - -10.395893557931172
    - 88.49620400015596
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.002051004844557
    onset: 2.049723541891031
    duration: 2.127274700198486
    rise: 0.7601469125032925
    off_axis_deg: 7.632833425712513
    tremor: 0.05581301078497406
  label: approach
  faults: []
- name: octagonal_prism-approach-21
  object:
    shape: octagonal_prism
    mass: 0.2873368443335284
    friction: 0.6048582398678627
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0470142570595222
    displacement:
    - -0.29415728376276473
    - 0.22334545167001713
    - -0.27119419624197766
    turn_deg:
    - -7.403293513488986
    - -1.4288752906823423
    - -57.72857139008518
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9311660580561933
    onset: 1.9765297431947881
    duration: 1.1827112876433392
    rise: 0.26757898007854714
    off_axis_deg: 0.0008565289805595455
    tremor: 0.008354271898454772
  label: approach
  faults: []
- name: octagonal_prism-approach-22
  object:
    shape: octagonal_prism
    mass: 0.21576455162871244
    friction: 1.0654038452740493
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6767091368557616
    displacement:
    - -0.13393806005971357
    - 0.06950374420706613
    - 0.24333932078534973
    turn_deg:
    - 8.708371303318698
    - -13.556508670314324
    - 50.95007463998479
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.9778350649278584
    duration: 2.105289453183449
    rise: 0.7389623197520834
    off_axis_deg: 5.774408391601941
    tremor: 0.00702672981313273
  label: approach
  faults: []
- name: octagonal_prism-approach-23
  object:
    shape: octagonal_prism
    mass: 0.13307293607700307
    friction: 1.3525883772044418
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0931063738348976
    displacement:
    - 0.2336688410677938
    - -0.2628882067971201
    - 0.15776424226353392
    turn_deg:
    - 27.572773574688966
    - -11.097837266057763
    - 37.96792289324004
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.409147054480142
    onset: 1.6766977331543411
    duration: 1.6873456758926033
    rise: 0.47325103703043464
    off_axis_deg: 18.82428888249774
    tremor: 0.02626467509767676
  label: approach
  faults: []
- name: octagonal_prism-sequence-front-up
  object:
    shape: octagonal_prism
    mass: 0.3458846769772126
    friction: 1.191925889241121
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
    magnitude: 3.6342815008634792
    onset: 0.5
    duration: 1.7623191442809865
    rise: 0.4979400002726174
    off_axis_deg: 9.090405918967587
    tremor: 0.05343226303595487
  - kind: pull
    direction: up
    magnitude: 2.945939403902374
    onset: 3.0623191442809867
    duration: 1.433433987413856
    rise: 0.6252660965975196
    off_axis_deg: 8.543762296057999
    tremor: 0.04954737523115245
  - kind: pull
    direction: back
    magnitude: 2.529297307185214
    onset: 5.295753131694842
    duration: 1.7085046608328813
    rise: 0.34424334520851785
    off_axis_deg: 14.199994238658412
    tremor: 0.04373854076001854
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-down
  object:
    shape: octagonal_prism
    mass: 0.08840266400320015
    friction: 1.412108587772348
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
    magnitude: 2.173675355260637
    onset: 0.5
    duration: 1.7088709849575003
    rise: 0.31794982523599713
    off_axis_deg: 0.09444476498275067
    tremor: 0.05089483298807467
  - kind: pull
    direction: down
    magnitude: 4.400845932663233
    onset: 3.0088709849575004
    duration: 2.172300071087939
    rise: 0.6827617539279497
    off_axis_deg: 7.431348615778271
    tremor: 0.00013699853719112198
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.981171056045439
    duration: 1.5478370683856548
    rise: 0.34655037316525844
    off_axis_deg: 2.8583244285630416
    tremor: 0.061524072949894544
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-twist
  object:
    shape: octagonal_prism
    mass: 0.3911359431632106
    friction: 0.7799256158774133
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
    magnitude: 4.422936274417641
    onset: 0.5
    duration: 1.3760929045901404
    rise: 0.47977437453122074
    off_axis_deg: 8.6950563476515
    tremor: 0.07735219424365194
  - kind: torque
    axis: roll
    magnitude: 0.01965897630850007
    onset: 2.6760929045901403
    duration: 0.8306700278977299
    rise: 0.2123201759320708
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.30676293248787
    duration: 1.2452083099213662
    rise: 0.3099836605119257
    off_axis_deg: 10.882718033559387
    tremor: 0.04203478588181273
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-bump
  object:
    shape: octagonal_prism
    mass: 0.2958506007169615
    friction: 0.6956704298493457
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
    magnitude: 1.9173807317796943
    onset: 0.5
    duration: 1.9632190985891165
    rise: 0.7036382333568634
    off_axis_deg: 8.597701326000816
    tremor: 0.05030745632857199
  - kind: impulse
    direction: up
    magnitude: 9.087419576238062
    onset: 3.2632190985891167
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.083219098589117
    duration: 1.7868791671459694
    rise: 0.346605702986238
    off_axis_deg: 15.902354904096967
    tremor: 0.04956418809601376
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-front
  object:
    shape: octagonal_prism
    mass: 0.45385986077207185
    friction: 1.2750426386174367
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
    magnitude: 1.0842172043240992
    onset: 0.5
    duration: 1.7766212387660565
    rise: 0.28560745773282686
    off_axis_deg: 4.3091347040677945
    tremor: 0.06669870420401783
  - kind: pull
    direction: front
    magnitude: 1.2156998335688187
    onset: 3.076621238766056
    duration: 2.1285885690367645
    rise: 0.7385201535215669
    off_axis_deg: 10.083472231720306
    tremor: 0.05825578916545809
  - kind: pull
    direction: back
    magnitude: 4.4841849185707705
    onset: 6.00520980780282
    duration: 1.2672878304735957
    rise: 0.45497524753224833
    off_axis_deg: 1.3542673924437576
    tremor: 0.03951803257411653
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-down
  object:
    shape: octagonal_prism
    mass: 0.30222870754705744
    friction: 0.9792088300563908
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
    magnitude: 2.1980023674987823
    onset: 0.5
    duration: 1.352141859506492
    rise: 0.4205062717697643
    off_axis_deg: 18.427633288043868
    tremor: 0.07029768143665187
  - kind: pull
    direction: down
    magnitude: 4.484528306296671
    onset: 2.652141859506492
    duration: 1.6893800419344602
    rise: 0.7778008565918479
    off_axis_deg: 1.3860908472743705
    tremor: 0.05258512752459788
  - kind: pull
    direction: back
    magnitude: 3.2034768432189713
    onset: 5.141521901440952
    duration: 1.640578852818601
    rise: 0.5860737058755421
    off_axis_deg: 16.679370708359148
    tremor: 0.07708936929806778
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-twist
  object:
    shape: octagonal_prism
    mass: 0.3728475655067361
    friction: 1.2917301064590576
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
    magnitude: 4.053025242590127
    onset: 0.5
    duration: 1.7004354745242234
    rise: 0.2567303236356311
    off_axis_deg: 7.367455898551906
    tremor: 0.061145165764991516
  - kind: torque
    axis: -yaw
    magnitude: 0.02296049211229171
    onset: 3.000435474524223
    duration: 1.1935933596849095
    rise: 0.48456277720833946
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.4329526756524804
    onset: 4.994028834209132
    duration: 1.7445330500800056
    rise: 0.7205037116498347
    off_axis_deg: 5.354722753130769
    tremor: 0.0456041789820011
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-bump
  object:
    shape: octagonal_prism
    mass: 0.08864838096998831
    friction: 1.2158650241498052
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
    magnitude: 2.7898402723290707
    onset: 0.5
    duration: 1.8003292915321865
    rise: 0.6157414151465991
    off_axis_deg: 15.018991265524349
    tremor: 0.07660985897990363
  - kind: impulse
    direction: right
    magnitude: 9.222412519597675
    onset: 3.1003292915321863
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.708910033165944
    onset: 3.9203292915321866
    duration: 1.2529017310597925
    rise: 0.23069694405159705
    off_axis_deg: 0.4619045708766789
    tremor: 0.024864239890132023
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-front
  object:
    shape: octagonal_prism
    mass: 0.15977463078210247
    friction: 0.9607902838399205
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
    magnitude: 1.111423670853421
    onset: 0.5
    duration: 1.4026546174959427
    rise: 0.5336977162679997
    off_axis_deg: 14.825826495615644
    tremor: 0.0678171430175735
  - kind: pull
    direction: front
    magnitude: 4.310544846677898
    onset: 2.7026546174959427
    duration: 1.375263409603892
    rise: 0.3447106494618215
    off_axis_deg: 1.911706544299474
    tremor: 0.019251699527149297
  - kind: pull
    direction: back
    magnitude: 2.0526289574715273
    onset: 4.877918027099835
    duration: 1.4638363986199527
    rise: 0.48520449690888795
    off_axis_deg: 12.457795376419288
    tremor: 0.019045246153076578
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-up
  object:
    shape: octagonal_prism
    mass: 0.09565015591563292
    friction: 1.4949039672548114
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
    magnitude: 1.045108685162071
    onset: 0.5
    duration: 2.066801038222673
    rise: 0.7249340328283678
    off_axis_deg: 19.602594734398135
    tremor: 0.028351920001072273
  - kind: pull
    direction: up
    magnitude: 4.7920541954307305
    onset: 3.3668010382226727
    duration: 1.4813208264102289
    rise: 0.218610881290494
    off_axis_deg: 5.310555188498968
    tremor: 0.0032239902205339187
  - kind: pull
    direction: back
    magnitude: 2.3170326014558817
    onset: 5.648121864632901
    duration: 2.072313902977041
    rise: 0.5975722050681349
    off_axis_deg: 5.078112397237023
    tremor: 0.00991381375063445
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-twist
  object:
    shape: octagonal_prism
    mass: 0.2882503252199082
    friction: 0.5468692565015474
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
    magnitude: 1.6896785097936364
    onset: 0.5
    duration: 1.554554976186209
    rise: 0.33713527698564794
    off_axis_deg: 12.281384946404867
    tremor: 0.07263146115400491
  - kind: torque
    axis: yaw
    magnitude: 0.02734289138805674
    onset: 2.8545549761862086
    duration: 1.45129524553748
    rise: 0.32433621443584465
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.63288770849747
    onset: 5.1058502217236885
    duration: 1.6682352343584395
    rise: 0.29957028139373915
    off_axis_deg: 9.217821122223304
    tremor: 0.008941612493141236
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-bump
  object:
    shape: octagonal_prism
    mass: 0.38045761158830155
    friction: 0.6944509034426309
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
    magnitude: 4.941645257476251
    onset: 0.5
    duration: 1.5511799948442988
    rise: 0.22856174124114953
    off_axis_deg: 14.964631106192584
    tremor: 0.06428957529135235
  - kind: impulse
    direction: right
    magnitude: 8.325314474309273
    onset: 2.8511799948442986
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.184877600285642
    onset: 3.671179994844299
    duration: 1.7993995156954834
    rise: 0.5835028121223154
    off_axis_deg: 3.945706866876857
    tremor: 0.060225567278373617
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-front
  object:
    shape: octagonal_prism
    mass: 0.3422138065060103
    friction: 0.8028214983542914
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
    magnitude: 0.010978476860899599
    onset: 0.5
    duration: 0.859608124589902
    rise: 0.20267814560026542
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.2353191803909302
    onset: 2.1596081245899024
    duration: 2.0657794809632173
    rise: 0.7275931407449163
    off_axis_deg: 3.474949943105423
    tremor: 0.0330853036192642
  - kind: pull
    direction: back
    magnitude: 4.253196816977923
    onset: 5.02538760555312
    duration: 2.2206575637025985
    rise: 0.7995622352419167
    off_axis_deg: 9.81643793242035
    tremor: 0.038444822101314016
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-up
  object:
    shape: octagonal_prism
    mass: 0.3078175030012994
    friction: 0.9960170975305609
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
    magnitude: 0.03290149336368887
    onset: 0.5
    duration: 1.186918030518731
    rise: 0.3937310521185885
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.24987307608182
    onset: 2.486918030518731
    duration: 1.517658316130672
    rise: 0.344804099908455
    off_axis_deg: 7.511835522150725
    tremor: 0.07916791498585385
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.8045763466494025
    duration: 1.6185381171678093
    rise: 0.5782791386225591
    off_axis_deg: 15.322544514836933
    tremor: 0.017164301320969903
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-down
  object:
    shape: octagonal_prism
    mass: 0.14624969594936216
    friction: 0.9179421475388965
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
    magnitude: 0.019432631403480338
    onset: 0.5
    duration: 1.283120695938005
    rise: 0.3222209984787676
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.524774976317828
    onset: 2.583120695938005
    duration: 2.08908291971456
    rise: 0.59001862969844
    off_axis_deg: 7.897163121167205
    tremor: 0.01738186863235881
  - kind: pull
    direction: back
    magnitude: 2.2394079291699476
    onset: 5.472203615652565
    duration: 1.7386085089631969
    rise: 0.7272161736876608
    off_axis_deg: 14.553873569537483
    tremor: 0.032017210210195254
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-bump
  object:
    shape: octagonal_prism
    mass: 0.4426421436615856
    friction: 0.6436512262745098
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
    magnitude: 0.03581146243427031
    onset: 0.5
    duration: 1.4384767493019863
    rise: 0.3486099889296067
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: front
    magnitude: 4.749669831913744
    onset: 2.738476749301986
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.1234777085761154
    onset: 3.5584767493019864
    duration: 1.0991533194198158
    rise: 0.25510331380984913
    off_axis_deg: 2.3641719618839185
    tremor: 0.015500996531719054
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-front
  object:
    shape: octagonal_prism
    mass: 0.07592416897713761
    friction: 1.000635889027146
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
    magnitude: 4.3415768413641755
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.168403096412243
    onset: 1.32
    duration: 1.6084946170486916
    rise: 0.3859625484559055
    off_axis_deg: 3.1565552325023094
    tremor: 0.02973957763866695
  - kind: pull
    direction: back
    magnitude: 4.18310318479989
    onset: 3.7284946170486917
    duration: 1.4198344312079376
    rise: 0.6181853921032057
    off_axis_deg: 6.063885115974932
    tremor: 0.07624930922716906
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-up
  object:
    shape: octagonal_prism
    mass: 0.47071045097815595
    friction: 1.4882330682627791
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
    magnitude: 6.971109417910501
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.5982578400616556
    onset: 1.32
    duration: 1.9293995595565432
    rise: 0.5601952668682428
    off_axis_deg: 17.391923421120723
    tremor: 0.03653234328828657
  - kind: pull
    direction: back
    magnitude: 2.073792865546581
    onset: 4.0493995595565435
    duration: 1.422718096962523
    rise: 0.30008096103252274
    off_axis_deg: 14.32204996664214
    tremor: 0.04235651345590563
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-down
  object:
    shape: octagonal_prism
    mass: 0.2520717780343584
    friction: 0.8941881382028771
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
    magnitude: 6.053461174375425
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.8661812382429233
    onset: 1.32
    duration: 1.5037633627988416
    rise: 0.3279650052347005
    off_axis_deg: 12.296570447324644
    tremor: 0.01580743314036635
  - kind: pull
    direction: back
    magnitude: 4.254444796415326
    onset: 3.623763362798842
    duration: 2.177179146192118
    rise: 0.7491584222352672
    off_axis_deg: 18.94501757468422
    tremor: 0.076102538556391
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-twist
  object:
    shape: octagonal_prism
    mass: 0.10660522897196348
    friction: 1.2721552322345993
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
    magnitude: 7.221918325285002
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: yaw
    magnitude: 0.02023116693350171
    onset: 1.32
    duration: 1.1762881455609167
    rise: 0.4899032162057458
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.2962881455609168
    duration: 2.0097403568501
    rise: 0.7475101409729927
    off_axis_deg: 4.80050386105596
    tremor: 0.0755108709223889
  label: sequence
  faults: []
- name: triangular_prism-back-0
  object:
    shape: triangular_prism
    mass: 0.33685408944717854
    friction: 0.5521164335711135
  grasp_force: 1.9513502312736364
  sensor_noise: 1.8628965161927438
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
    magnitude: 4.452056538066009
    onset: 0.5
    duration: 1.3449740724007562
    rise: 0.5377375782591902
    off_axis_deg: 15.631403116128556
    tremor: 0.0638944296473256
  label: back
  faults: []
- name: triangular_prism-back-1
  object:
    shape: triangular_prism
    mass: 0.1367046904023443
    friction: 0.5992323053581126
  grasp_force: 2.16627771117606
  sensor_noise: 0.9328677110471624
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
    magnitude: 1.8132215407142094
    onset: 0.5
    duration: 1.707847370849074
    rise: 0.21469687170615476
    off_axis_deg: 17.110803676690246
    tremor: 0.05808243836804072
  label: back
  faults: []
- name: triangular_prism-back-2
  object:
    shape: triangular_prism
    mass: 0.12023195503722532
    friction: 1.229302952917995
  grasp_force: 2.2947515990338396
  sensor_noise: 0.7484647078889914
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
    magnitude: 1.9004448229414082
    onset: 0.5
    duration: 1.492386196450786
    rise: 0.6267760842882291
    off_axis_deg: 19.775843106288328
    tremor: 0.07825247197358516
  label: back
  faults: []
- name: triangular_prism-back-3
  object:
    shape: triangular_prism
    mass: 0.05169982533429565
    friction: 0.5851817463445252
  grasp_force: 2.204319453060388
  sensor_noise: 0.5205886228878338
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
    magnitude: 1.1488857827857535
    onset: 0.5
    duration: 1.1209695224637097
    rise: 0.25086931813803026
    off_axis_deg: 3.4262002633036492
    tremor: 0.073067589582472
  label: back
  faults: []
- name: triangular_prism-back-4
  object:
    shape: triangular_prism
    mass: 0.1379686260933257
    friction: 1.0558049778437857
  grasp_force: 1.9370428370500672
  sensor_noise: 0.8637097169424144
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
    magnitude: 2.5509308219252103
    onset: 0.5
    duration: 1.8538679813093357
    rise: 0.6635926889767009
    off_axis_deg: 19.79106137426118
    tremor: 0.044862412627653246
  label: back
  faults: []
- name: triangular_prism-back-5
  object:
    shape: triangular_prism
    mass: 0.35081795040339314
    friction: 1.3790741106668185
  grasp_force: 2.238939114413631
  sensor_noise: 1.7197876400425238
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
    magnitude: 2.6673207410742377
    onset: 0.5
    duration: 1.949506231111981
    rise: 0.7917231436831038
    off_axis_deg: 8.117982008371673
    tremor: 0.06977738708977689
  label: back
  faults: []
- name: triangular_prism-back-6
  object:
    shape: triangular_prism
    mass: 0.2781609627287222
    friction: 0.8905136102852377
  grasp_force: 1.864313302091202
  sensor_noise: 1.3765510180892369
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
    magnitude: 4.336814673336224
    onset: 0.5
    duration: 1.9238162927306302
    rise: 0.5907489726051762
    off_axis_deg: 4.053613990629097
    tremor: 0.010874412204691994
  label: back
  faults: []
- name: triangular_prism-back-7
  object:
    shape: triangular_prism
    mass: 0.4838359911231184
    friction: 0.6099424349412428
  grasp_force: 1.7858201839826189
  sensor_noise: 1.4017468246952953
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
    magnitude: 3.3561790466570445
    onset: 0.5
    duration: 1.1311938673629762
    rise: 0.2467086967248379
    off_axis_deg: 14.085303836710949
    tremor: 0.07109102872750056
  label: back
  faults: []
- name: triangular_prism-back-8
  object:
    shape: triangular_prism
    mass: 0.36882703871692546
    friction: 1.2453809929479371
  grasp_force: 2.0488783174536382
  sensor_noise: 1.3095556668599662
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
    magnitude: 3.113169840624622
    onset: 0.5
    duration: 1.2625029283876668
    rise: 0.2280355566056208
    off_axis_deg: 18.098001808057102
    tremor: 0.06869359637070002
  label: back
  faults: []
- name: triangular_prism-back-9
  object:
    shape: triangular_prism
    mass: 0.4324635191057544
    friction: 1.3370751185436487
  grasp_force: 2.093083194682036
  sensor_noise: 1.7971786585509038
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
    magnitude: 4.876892063366948
    onset: 0.5
    duration: 1.624112525660565
    rise: 0.3090555498108877
    off_axis_deg: 11.382991527657275
    tremor: 0.07539412050218655
  label: back
  faults: []
- name: triangular_prism-back-10
  object:
    shape: triangular_prism
    mass: 0.4692869597466551
    friction: 0.9718678749350469
  grasp_force: 2.178653234520037
  sensor_noise: 1.8867595179819612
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
    magnitude: 3.007382732030193
    onset: 0.5
    duration: 1.0790706576063123
    rise: 0.27472719270168944
    off_axis_deg: 5.47345560036349
    tremor: 0.03305497111689486
  label: back
  faults: []
- name: triangular_prism-back-11
  object:
    shape: triangular_prism
    mass: 0.48753167955760074
    friction: 1.4542851102427785
  grasp_force: 2.0484376439186924
  sensor_noise: 1.3374822263210326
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
    magnitude: 1.3416996910556818
    onset: 0.5
    duration: 1.6042635556447575
    rise: 0.6172027191321565
    off_axis_deg: 12.780719321522415
    tremor: 0.042232584377952846
  label: back
  faults: []
- name: triangular_prism-back-12
  object:
    shape: triangular_prism
    mass: 0.3654435039782317
    friction: 0.6898499311368934
  grasp_force: 1.7856018645657812
  sensor_noise: 1.19324633013548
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
    magnitude: 1.8606581788122516
    onset: 0.5
    duration: 1.3273044757821197
    rise: 0.4474886969247669
    off_axis_deg: 15.442461752104215
    tremor: 0.057247794917737654
  label: back
  faults: []
- name: triangular_prism-back-13
  object:
    shape: triangular_prism
    mass: 0.2801296226971573
    friction: 1.4086566715080673
  grasp_force: 2.2150662474102756
  sensor_noise: 1.8232525053095507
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
    magnitude: 3.2057609412660977
    onset: 0.5
    duration: 1.6807632153231111
    rise: 0.31350661815634406
    off_axis_deg: 10.918604671879077
    tremor: 0.0614356503823205
  label: back
  faults: []
- name: triangular_prism-back-14
  object:
    shape: triangular_prism
    mass: 0.0803233061531473
    friction: 1.1611881015357044
  grasp_force: 2.0115973901749418
  sensor_noise: 1.6664273895943524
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
    magnitude: 1.0026894735990517
    onset: 0.5
    duration: 1.9724014710325906
    rise: 0.6791282521231665
    off_axis_deg: 16.951865713907416
    tremor: 0.051161572449103396
  label: back
  faults: []
- name: triangular_prism-back-15
  object:
    shape: triangular_prism
    mass: 0.20670958724596888
    friction: 1.3740467783939418
  grasp_force: 1.845473629254789
  sensor_noise: 1.5137649595337306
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
    magnitude: 4.612000315590771
    onset: 0.5
    duration: 1.1833248594007226
    rise: 0.3730327289201032
    off_axis_deg: 9.203934791910358
    tremor: 0.018025312047878047
  label: back
  faults: []
- name: triangular_prism-back-16
  object:
    shape: triangular_prism
    mass: 0.14806009416911878
    friction: 1.1290586765907769
  grasp_force: 1.8800033849152915
  sensor_noise: 1.4876377266006615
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
    magnitude: 4.439844299237011
    onset: 0.5
    duration: 1.566831821392886
    rise: 0.4279703450960282
    off_axis_deg: 1.881315190531192
    tremor: 0.041865647194663846
  label: back
  faults: []
- name: triangular_prism-back-17
  object:
    shape: triangular_prism
    mass: 0.48483173334307256
    friction: 1.0068010544965205
  grasp_force: 1.8896634059633406
  sensor_noise: 1.736259926765435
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
    magnitude: 1.1695897300306735
    onset: 0.5
    duration: 1.6972877284034038
    rise: 0.7340106917577018
    off_axis_deg: 14.67784593474821
    tremor: 0.023636154731107712
  label: back
  faults: []
- name: triangular_prism-back-18
  object:
    shape: triangular_prism
    mass: 0.4788501126955133
    friction: 1.317398740935808
  grasp_force: 1.931360388071568
  sensor_noise: 1.2837189849698392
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
    magnitude: 4.502331387163531
    onset: 0.5
    duration: 1.6957074253523277
    rise: 0.727201427740106
    off_axis_deg: 7.367427895607779
    tremor: 0.01151497879259571
  label: back
  faults: []
- name: triangular_prism-back-19
  object:
    shape: triangular_prism
    mass: 0.44455429813703135
    friction: 1.0630489553136382
  grasp_force: 2.0678690898982826
  sensor_noise: 1.5568319136307667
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
    magnitude: 1.4710827603890992
    onset: 0.5
    duration: 1.1292030291323591
    rise: 0.22957255221496078
    off_axis_deg: 18.55160717466824
    tremor: 0.030083297274976387
  label: back
  faults: []
- name: triangular_prism-back-20
  object:
    shape: triangular_prism
    mass: 0.10511559267638168
    friction: 0.5480603072768435
  grasp_force: 2.096134832415644
  sensor_noise: 1.9363845189959343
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
    magnitude: 2.5887465500283895
    onset: 0.5
    duration: 1.5852720041654187
    rise: 0.3255251701912909
    off_axis_deg: 10.838368349438888
    tremor: 0.07574709856157791
  label: back
  faults: []
- name: triangular_prism-back-21
  object:
    shape: triangular_prism
    mass: 0.1487516058651075
    friction: 1.4848920058872745
  grasp_force: 2.0238468968605354
  sensor_noise: 1.5680184548138871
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
    magnitude: 3.1978430126903903
    onset: 0.5
    duration: 1.6949598950788225
    rise: 0.4183668667203162
    off_axis_deg: 17.018079351208186
    tremor: 0.039755189955412704
  label: back
  faults: []
- name: triangular_prism-back-22
  object:
    shape: triangular_prism
    mass: 0.08801605730176304
    friction: 0.5467570430532918
  grasp_force: 2.206894840626338
  sensor_noise: 0.8371277777176053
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
    magnitude: 1.6005997712650495
    onset: 0.5
    duration: 1.3864073953309215
    rise: 0.2707359095311182
    off_axis_deg: 11.192488667934107
    tremor: 0.04877504303551472
  label: back
  faults: []
- name: triangular_prism-back-23
  object:
    shape: triangular_prism
    mass: 0.33337132001331643
    friction: 1.0875808489986616
  grasp_force: 2.103476646440639
  sensor_noise: 1.8446601588050207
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
    magnitude: 4.6882312749515584
    onset: 0.5
    duration: 1.61549855591054
    rise: 0.5145333196880457
    off_axis_deg: 5.411209807553368
    tremor: 0.05429748786056248
  label: back
  faults: []
- name: triangular_prism-front-0
  object:
    shape: triangular_prism
    mass: 0.4036267903909858
    friction: 1.1829932583823761
  grasp_force: 1.8653265156025698
  sensor_noise: 1.046033950990475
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
    magnitude: 3.711991091335487
    onset: 0.5
    duration: 1.1499093247635055
    rise: 0.21981800875513044
    off_axis_deg: 11.304709280517091
    tremor: 0.026702700270193426
  label: front
  faults: []
- name: triangular_prism-front-1
  object:
    shape: triangular_prism
    mass: 0.467493345718357
    friction: 0.6184470169382398
  grasp_force: 1.7478314829894186
  sensor_noise: 1.4163757736051945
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
    magnitude: 1.9075329341388456
    onset: 0.5
    duration: 1.1627965284817567
    rise: 0.24569004728413127
    off_axis_deg: 4.340891432172618
    tremor: 0.0777352024523188
  label: front
  faults: []
- name: triangular_prism-front-2
  object:
    shape: triangular_prism
    mass: 0.28761662759054524
    friction: 1.215214786845849
  grasp_force: 1.8031711265036234
  sensor_noise: 1.499354759851127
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
    magnitude: 1.8201779782102019
    onset: 0.5
    duration: 1.6254004228014725
    rise: 0.31565063851990305
    off_axis_deg: 7.084639804968845
    tremor: 0.03314470979993458
  label: front
  faults: []
- name: triangular_prism-front-3
  object:
    shape: triangular_prism
    mass: 0.36373193500384343
    friction: 1.4801931062502502
  grasp_force: 2.035933462424068
  sensor_noise: 0.5544319282197108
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
    magnitude: 4.618813638662385
    onset: 0.5
    duration: 1.31321958878836
    rise: 0.30924480443863267
    off_axis_deg: 7.856025502242055
    tremor: 0.008926215100472853
  label: front
  faults: []
- name: triangular_prism-front-4
  object:
    shape: triangular_prism
    mass: 0.4258449829603886
    friction: 1.4470292695390636
  grasp_force: 1.90275706977282
  sensor_noise: 1.7091253649229916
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
    magnitude: 2.8866561015192724
    onset: 0.5
    duration: 2.087198834235281
    rise: 0.6191058343438426
    off_axis_deg: 3.266480275848842
    tremor: 0.05548275413923911
  label: front
  faults: []
- name: triangular_prism-front-5
  object:
    shape: triangular_prism
    mass: 0.30457183753636397
    friction: 0.8824934099166639
  grasp_force: 2.2763924254199406
  sensor_noise: 0.5184091589161994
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
    magnitude: 2.5947588256922276
    onset: 0.5
    duration: 1.5929250281361802
    rise: 0.4348626039289123
    off_axis_deg: 9.96202132129641
    tremor: 0.053762994312597324
  label: front
  faults: []
- name: triangular_prism-front-6
  object:
    shape: triangular_prism
    mass: 0.26205941739025834
    friction: 0.9085036559502827
  grasp_force: 2.286445834785047
  sensor_noise: 1.4297129391707228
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
    magnitude: 3.3970018300667215
    onset: 0.5
    duration: 2.1872404394760347
    rise: 0.7167675331291634
    off_axis_deg: 12.490186645384927
    tremor: 0.05622182845269725
  label: front
  faults: []
- name: triangular_prism-front-7
  object:
    shape: triangular_prism
    mass: 0.42348885757992943
    friction: 1.3142534760156073
  grasp_force: 1.8929028800777266
  sensor_noise: 1.2032153345212704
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
    magnitude: 2.870034037652672
    onset: 0.5
    duration: 1.0920008027463413
    rise: 0.23243514477945662
    off_axis_deg: 19.336645250978265
    tremor: 0.0610080685655218
  label: front
  faults: []
- name: triangular_prism-front-8
  object:
    shape: triangular_prism
    mass: 0.28956501338804047
    friction: 0.79696461397557
  grasp_force: 2.039390121124606
  sensor_noise: 1.3496838933614261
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
    magnitude: 2.1610390945525215
    onset: 0.5
    duration: 1.738072787877201
    rise: 0.2822763934765659
    off_axis_deg: 19.673341617321242
    tremor: 0.054312408109834114
  label: front
  faults: []
- name: triangular_prism-front-9
  object:
    shape: triangular_prism
    mass: 0.08910605143682604
    friction: 1.0798692268953298
  grasp_force: 1.7384079793104692
  sensor_noise: 1.4580026470727698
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
    magnitude: 3.5968861053623424
    onset: 0.5
    duration: 1.7985434601319557
    rise: 0.339434688494312
    off_axis_deg: 17.93233016653684
    tremor: 0.03155998760485309
  label: front
  faults: []
- name: triangular_prism-front-10
  object:
    shape: triangular_prism
    mass: 0.46812890296380144
    friction: 1.2418675333430012
  grasp_force: 2.2028023157602217
  sensor_noise: 0.9866586327591169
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
    magnitude: 2.0305164920613405
    onset: 0.5
    duration: 1.3800022203062952
    rise: 0.2563697428675481
    off_axis_deg: 0.5562133775781919
    tremor: 0.07898224039951911
  label: front
  faults: []
- name: triangular_prism-front-11
  object:
    shape: triangular_prism
    mass: 0.30814866551356745
    friction: 0.7860748418895146
  grasp_force: 1.799792976448738
  sensor_noise: 1.9997225709054298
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
    magnitude: 4.020877581838786
    onset: 0.5
    duration: 1.198259990872744
    rise: 0.28016961297790477
    off_axis_deg: 6.380198311703573
    tremor: 0.0629639011528078
  label: front
  faults: []
- name: triangular_prism-front-12
  object:
    shape: triangular_prism
    mass: 0.2573051556500068
    friction: 1.4521990366575
  grasp_force: 2.1799517290152357
  sensor_noise: 1.4137372568837083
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
    magnitude: 4.682004372187118
    onset: 0.5
    duration: 1.7840566152437325
    rise: 0.5151394578047187
    off_axis_deg: 15.74913288388287
    tremor: 0.053211469628694844
  label: front
  faults: []
- name: triangular_prism-front-13
  object:
    shape: triangular_prism
    mass: 0.1677465382967156
    friction: 1.483238213059223
  grasp_force: 2.2967352170774546
  sensor_noise: 0.8894455352647699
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
    magnitude: 3.452147110241912
    onset: 0.5
    duration: 1.638426554469102
    rise: 0.6495218265264882
    off_axis_deg: 3.337692196955502
    tremor: 0.06435768431236151
  label: front
  faults: []
- name: triangular_prism-front-14
  object:
    shape: triangular_prism
    mass: 0.36939149382204983
    friction: 1.4724509522714095
  grasp_force: 1.7807616952131262
  sensor_noise: 1.726902300675555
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
    magnitude: 3.9246060388000314
    onset: 0.5
    duration: 1.4865635465102205
    rise: 0.541935999323708
    off_axis_deg: 2.173526677029989
    tremor: 0.06486162656346235
  label: front
  faults: []
- name: triangular_prism-front-15
  object:
    shape: triangular_prism
    mass: 0.34565246829449897
    friction: 1.2135435714909333
  grasp_force: 1.921167084859103
  sensor_noise: 1.3280978374718444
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
    magnitude: 4.230072521735766
    onset: 0.5
    duration: 1.6289981221485013
    rise: 0.503533705842913
    off_axis_deg: 17.93685191443491
    tremor: 0.07187360412686854
  label: front
  faults: []
- name: triangular_prism-front-16
  object:
    shape: triangular_prism
    mass: 0.2804583534228022
    friction: 0.866734798290339
  grasp_force: 2.0051027237154724
  sensor_noise: 1.4230458736632472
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
    magnitude: 4.486953637935027
    onset: 0.5
    duration: 1.4179867316574086
    rise: 0.4055533677458223
    off_axis_deg: 5.536199187952409
    tremor: 0.03979796280937212
  label: front
  faults: []
- name: triangular_prism-front-17
  object:
    shape: triangular_prism
    mass: 0.17015638539696964
    friction: 0.9910092352926423
  grasp_force: 2.0902595760882168
  sensor_noise: 1.4412805967757691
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
    magnitude: 1.5640031322824166
    onset: 0.5
    duration: 1.0367405591701926
    rise: 0.21119658534146404
    off_axis_deg: 2.7322319099709125
    tremor: 0.04428733709518278
  label: front
  faults: []
- name: triangular_prism-front-18
  object:
    shape: triangular_prism
    mass: 0.28670865503794046
    friction: 0.7536371514309977
  grasp_force: 2.127812276241105
  sensor_noise: 0.518731450735215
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
    magnitude: 1.293312248934054
    onset: 0.5
    duration: 1.6378105582184892
    rise: 0.42710387685466966
    off_axis_deg: 9.998345388323369
    tremor: 0.0012885263526831192
  label: front
  faults: []
- name: triangular_prism-front-19
  object:
    shape: triangular_prism
    mass: 0.47257972470087883
    friction: 1.1575606714752142
  grasp_force: 2.1242556062389286
  sensor_noise: 1.0309706149455402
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
    magnitude: 2.8098390318212476
    onset: 0.5
    duration: 1.565456247466349
    rise: 0.4213278852177007
    off_axis_deg: 11.52664108441879
    tremor: 0.05525221170131091
  label: front
  faults: []
- name: triangular_prism-front-20
  object:
    shape: triangular_prism
    mass: 0.3233100288817173
    friction: 1.1193942857846026
  grasp_force: 1.9497519117326438
  sensor_noise: 1.8835842191038659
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
    magnitude: 2.034293009122439
    onset: 0.5
    duration: 2.07080647872879
    rise: 0.7216778460064848
    off_axis_deg: 3.626731744331293
    tremor: 0.07556235696449179
  label: front
  faults: []
- name: triangular_prism-front-21
  object:
    shape: triangular_prism
    mass: 0.3991381388006242
    friction: 0.7547232597674021
  grasp_force: 2.0937242960927644
  sensor_noise: 1.4802066940500125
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
    magnitude: 3.904982943186498
    onset: 0.5
    duration: 1.7801634116285214
    rise: 0.7259605599394674
    off_axis_deg: 6.401655431212234
    tremor: 0.05291517673379341
  label: front
  faults: []
- name: triangular_prism-front-22
  object:
    shape: triangular_prism
    mass: 0.1324812755219581
    friction: 0.660620583435431
  grasp_force: 1.714468823091615
  sensor_noise: 1.0081947134136255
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
    magnitude: 3.5216636837437236
    onset: 0.5
    duration: 1.1534319670471356
    rise: 0.25063811656053836
    off_axis_deg: 15.15038799139576
    tremor: 0.05309902722087373
  label: front
  faults: []
- name: triangular_prism-front-23
  object:
    shape: triangular_prism
    mass: 0.31680029206751925
    friction: 0.6185586841562706
  grasp_force: 2.0513774430620666
  sensor_noise: 1.924186502866645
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
    magnitude: 2.052992144227658
    onset: 0.5
    duration: 1.8057174627313495
    rise: 0.5824459435271971
    off_axis_deg: 10.653185570655001
    tremor: 0.01507745221613222
  label: front
  faults: []
- name: triangular_prism-up-0
  object:
    shape: triangular_prism
    mass: 0.2634268376856883
    friction: 0.5364803957758988
  grasp_force: 2.1845683974055827
  sensor_noise: 1.5780984162690694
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
    magnitude: 4.551387128379162
    onset: 0.5
    duration: 1.761274083102935
    rise: 0.46134594484462643
    off_axis_deg: 15.677820470531056
    tremor: 0.06249173117234378
  label: up
  faults: []
- name: triangular_prism-up-1
  object:
    shape: triangular_prism
    mass: 0.3815615887601409
    friction: 1.0976659222155591
  grasp_force: 2.2998683863709553
  sensor_noise: 1.7642286015989357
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
    magnitude: 1.3115918245805336
    onset: 0.5
    duration: 1.6773375040844813
    rise: 0.3891606796461372
    off_axis_deg: 0.8135619731860277
    tremor: 0.003940465059363092
  label: up
  faults: []
- name: triangular_prism-up-2
  object:
    shape: triangular_prism
    mass: 0.458838497389936
    friction: 0.9977833199078913
  grasp_force: 2.055183635560484
  sensor_noise: 1.336349457216473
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
    magnitude: 3.481048570888511
    onset: 0.5
    duration: 1.6748868599110842
    rise: 0.46684528118474106
    off_axis_deg: 14.447799663856497
    tremor: 0.028451666360461675
  label: up
  faults: []
- name: triangular_prism-up-3
  object:
    shape: triangular_prism
    mass: 0.17252758242580485
    friction: 0.6917847962791374
  grasp_force: 1.8621931502221534
  sensor_noise: 0.9827644010135108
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
    magnitude: 2.8831916997991214
    onset: 0.5
    duration: 2.034389714672385
    rise: 0.5692758299502829
    off_axis_deg: 9.057238589225616
    tremor: 0.025909727335543326
  label: up
  faults: []
- name: triangular_prism-up-4
  object:
    shape: triangular_prism
    mass: 0.0880926335033901
    friction: 1.3901908795444977
  grasp_force: 1.9133648228095226
  sensor_noise: 1.4102522408871998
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
    magnitude: 3.462958493813697
    onset: 0.5
    duration: 1.231165424712819
    rise: 0.37658503633669826
    off_axis_deg: 12.932492189160643
    tremor: 0.06425043236811523
  label: up
  faults: []
- name: triangular_prism-up-5
  object:
    shape: triangular_prism
    mass: 0.2374663920728623
    friction: 1.0515260423756567
  grasp_force: 2.1786802809036168
  sensor_noise: 1.2959139121641874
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
    magnitude: 2.5905712643226075
    onset: 0.5
    duration: 1.6687062760184372
    rise: 0.5097835707985983
    off_axis_deg: 2.81104643505395
    tremor: 0.01609471953644334
  label: up
  faults: []
- name: triangular_prism-up-6
  object:
    shape: triangular_prism
    mass: 0.222997592749816
    friction: 1.0515167836540087
  grasp_force: 1.7445996645466009
  sensor_noise: 1.7538360525569205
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
    magnitude: 3.3235836389875555
    onset: 0.5
    duration: 1.2917817700851972
    rise: 0.4746785175124639
    off_axis_deg: 12.334903670469187
    tremor: 0.015164540409267025
  label: up
  faults: []
- name: triangular_prism-up-7
  object:
    shape: triangular_prism
    mass: 0.33044290492401385
    friction: 1.4794963122521885
  grasp_force: 1.9621747719081915
  sensor_noise: 1.9867749528400844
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
    magnitude: 2.8812456592547777
    onset: 0.5
    duration: 1.8659334525644082
    rise: 0.434393405927964
    off_axis_deg: 14.45076541973046
    tremor: 0.06765395531788697
  label: up
  faults: []
- name: triangular_prism-up-8
  object:
    shape: triangular_prism
    mass: 0.46306501523373333
    friction: 0.6049059243135325
  grasp_force: 1.8808179940770964
  sensor_noise: 0.5044751931822672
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
    magnitude: 3.975304341675604
    onset: 0.5
    duration: 1.3299434517320465
    rise: 0.3795368492945052
    off_axis_deg: 0.4238555346971351
    tremor: 0.014262656041715501
  label: up
  faults: []
- name: triangular_prism-up-9
  object:
    shape: triangular_prism
    mass: 0.12663242955031007
    friction: 0.6089670862953191
  grasp_force: 1.8852630762235683
  sensor_noise: 1.3963870827511862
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
    magnitude: 3.995926658725886
    onset: 0.5
    duration: 1.5673891289501714
    rise: 0.321806451475687
    off_axis_deg: 12.695226791637053
    tremor: 0.026453544490121716
  label: up
  faults: []
- name: triangular_prism-up-10
  object:
    shape: triangular_prism
    mass: 0.4464806243332045
    friction: 0.9418717314096616
  grasp_force: 1.898169441229667
  sensor_noise: 1.0223157104160712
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
    magnitude: 4.004001587642054
    onset: 0.5
    duration: 1.5438331856388952
    rise: 0.6548601829648069
    off_axis_deg: 18.59485099767691
    tremor: 0.050961947061141384
  label: up
  faults: []
- name: triangular_prism-up-11
  object:
    shape: triangular_prism
    mass: 0.1308232481453086
    friction: 1.1346984638653366
  grasp_force: 2.02408455299104
  sensor_noise: 1.9911081920212568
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
    magnitude: 4.643315115912042
    onset: 0.5
    duration: 1.5572277975217572
    rise: 0.32963819214028856
    off_axis_deg: 7.7880774046391
    tremor: 0.038530040606640344
  label: up
  faults: []
- name: triangular_prism-up-12
  object:
    shape: triangular_prism
    mass: 0.2883345697884184
    friction: 0.8404971818076324
  grasp_force: 2.0004577072770022
  sensor_noise: 1.1927652615799276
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
    magnitude: 3.882072373694399
    onset: 0.5
    duration: 1.3722537551198766
    rise: 0.2410007474028527
    off_axis_deg: 16.97035957532567
    tremor: 0.05553007672019542
  label: up
  faults: []
- name: triangular_prism-up-13
  object:
    shape: triangular_prism
    mass: 0.08054867208690313
    friction: 1.0548277911313941
  grasp_force: 1.977827048843249
  sensor_noise: 0.9190063523385317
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
    magnitude: 2.4762595820536406
    onset: 0.5
    duration: 1.9779006767930478
    rise: 0.7751873797099997
    off_axis_deg: 11.238366074403155
    tremor: 0.07530570735902332
  label: up
  faults: []
- name: triangular_prism-up-14
  object:
    shape: triangular_prism
    mass: 0.20717072730568054
    friction: 0.7785241876126794
  grasp_force: 2.2524815162971956
  sensor_noise: 1.2197384248283334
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
    magnitude: 1.2753245192888714
    onset: 0.5
    duration: 1.9216678859246064
    rise: 0.47828432336058496
    off_axis_deg: 9.162162236423434
    tremor: 0.06555887486504071
  label: up
  faults: []
- name: triangular_prism-up-15
  object:
    shape: triangular_prism
    mass: 0.3534966614381124
    friction: 0.8649652066895519
  grasp_force: 1.841567207389657
  sensor_noise: 1.996743953024558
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
    magnitude: 4.787801817897238
    onset: 0.5
    duration: 1.3240738655827369
    rise: 0.3952602594202954
    off_axis_deg: 16.04191596653221
    tremor: 0.013362505896770332
  label: up
  faults: []
- name: triangular_prism-up-16
  object:
    shape: triangular_prism
    mass: 0.2944842909231519
    friction: 1.476682127873116
  grasp_force: 2.0116588174814667
  sensor_noise: 1.3619893616871495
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
    magnitude: 1.2027316935381895
    onset: 0.5
    duration: 1.8738196428593403
    rise: 0.7551404797057144
    off_axis_deg: 2.509655111451905
    tremor: 0.023410218814197768
  label: up
  faults: []
- name: triangular_prism-up-17
  object:
    shape: triangular_prism
    mass: 0.39311424878636664
    friction: 0.6617860860603662
  grasp_force: 2.0212472207954666
  sensor_noise: 1.2645613420173705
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
    magnitude: 1.1571895732476656
    onset: 0.5
    duration: 1.368556465324904
    rise: 0.4471729391300172
    off_axis_deg: 13.603790945341778
    tremor: 0.016537710476701797
  label: up
  faults: []
- name: triangular_prism-up-18
  object:
    shape: triangular_prism
    mass: 0.2658546568566458
    friction: 0.5432437983355883
  grasp_force: 1.8110149414306564
  sensor_noise: 1.7973632620526394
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
    magnitude: 1.2612088416052476
    onset: 0.5
    duration: 2.1073001185594826
    rise: 0.7359618958423793
    off_axis_deg: 13.803694498042107
    tremor: 0.025263183295197607
  label: up
  faults: []
- name: triangular_prism-up-19
  object:
    shape: triangular_prism
    mass: 0.3768711482482444
    friction: 1.2695409015367831
  grasp_force: 2.1934898116660775
  sensor_noise: 0.6800999701009065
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
    magnitude: 4.402408306420493
    onset: 0.5
    duration: 2.0872785950575357
    rise: 0.6780533314840502
    off_axis_deg: 18.287043040482736
    tremor: 0.05970554128041319
  label: up
  faults: []
- name: triangular_prism-up-20
  object:
    shape: triangular_prism
    mass: 0.229144744327071
    friction: 1.179192838121054
  grasp_force: 2.2924832975308815
  sensor_noise: 0.913782591298507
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
    magnitude: 1.097359061029731
    onset: 0.5
    duration: 1.5623869170761735
    rise: 0.6758970617701066
    off_axis_deg: 10.708188642952583
    tremor: 0.04754368266380982
  label: up
  faults: []
- name: triangular_prism-up-21
  object:
    shape: triangular_prism
    mass: 0.4678215285973353
    friction: 0.7098253624061065
  grasp_force: 1.9779699718202384
  sensor_noise: 0.9329551947749364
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
    magnitude: 3.9185124281972827
    onset: 0.5
    duration: 1.5175447701203537
    rise: 0.7110425972589909
    off_axis_deg: 0.7634553259366572
    tremor: 0.008137141244920008
  label: up
  faults: []
- name: triangular_prism-up-22
  object:
    shape: triangular_prism
    mass: 0.30051008693101994
    friction: 1.4138829543369211
  grasp_force: 1.7815693765356873
  sensor_noise: 1.328742859092362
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
    magnitude: 4.497025440167594
    onset: 0.5
    duration: 1.7460075476190875
    rise: 0.4075217357154549
    off_axis_deg: 18.499396686290396
    tremor: 0.026447354800988004
  label: up
  faults: []
- name: triangular_prism-up-23
  object:
    shape: triangular_prism
    mass: 0.32266519644724856
    friction: 1.0381256561550183
  grasp_force: 1.9203725644076308
  sensor_noise: 0.828289868959093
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
    magnitude: 3.999543846965177
    onset: 0.5
    duration: 1.491621158950685
    rise: 0.24249171395814142
    off_axis_deg: 5.212689294161876
    tremor: 0.07144117736377648
  label: up
  faults: []
- name: triangular_prism-down-0
  object:
    shape: triangular_prism
    mass: 0.441938802678513
    friction: 1.3319388382194948
  grasp_force: 1.7266549478040105
  sensor_noise: 1.788570914992757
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
    magnitude: 1.2483067339670995
    onset: 0.5
    duration: 1.385928371020422
    rise: 0.3957620765720895
    off_axis_deg: 13.280717388501547
    tremor: 0.07088803484603147
  label: down
  faults: []
- name: triangular_prism-down-1
  object:
    shape: triangular_prism
    mass: 0.14442188304491596
    friction: 0.5936763208557957
  grasp_force: 2.0307097441356268
  sensor_noise: 1.1056439544603425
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
    magnitude: 2.251783123985632
    onset: 0.5
    duration: 2.002440892916694
    rise: 0.705560993449204
    off_axis_deg: 17.61448098849987
    tremor: 0.009857890288714737
  label: down
  faults: []
- name: triangular_prism-down-2
  object:
    shape: triangular_prism
    mass: 0.1318726888991715
    friction: 0.9650265351978355
  grasp_force: 1.994061538196152
  sensor_noise: 0.7865867186202008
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
    magnitude: 1.2323464039289704
    onset: 0.5
    duration: 2.190558558849318
    rise: 0.7650288507231602
    off_axis_deg: 7.1185615792208505
    tremor: 0.02248992352423989
  label: down
  faults: []
- name: triangular_prism-down-3
  object:
    shape: triangular_prism
    mass: 0.14857755760283653
    friction: 1.0361508694643198
  grasp_force: 1.8603566955782262
  sensor_noise: 0.6687470650816334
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
    magnitude: 2.7212586280571256
    onset: 0.5
    duration: 2.211872067220317
    rise: 0.7743401507738548
    off_axis_deg: 0.01784296605128466
    tremor: 0.003311228808275981
  label: down
  faults: []
- name: triangular_prism-down-4
  object:
    shape: triangular_prism
    mass: 0.4558954537967508
    friction: 1.2630363616923996
  grasp_force: 2.0853132215222177
  sensor_noise: 0.8361340520013598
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
    magnitude: 4.8438893462784804
    onset: 0.5
    duration: 1.082154836400044
    rise: 0.2707628007059274
    off_axis_deg: 11.825541544272813
    tremor: 0.04106118017916833
  label: down
  faults: []
- name: triangular_prism-down-5
  object:
    shape: triangular_prism
    mass: 0.23770475729366436
    friction: 1.480060906273835
  grasp_force: 1.7140425931996355
  sensor_noise: 1.8330336045566942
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
    magnitude: 1.1318030336802392
    onset: 0.5
    duration: 1.3201610208645596
    rise: 0.44999861008060166
    off_axis_deg: 19.557691239131746
    tremor: 0.046249636941310256
  label: down
  faults: []
- name: triangular_prism-down-6
  object:
    shape: triangular_prism
    mass: 0.30652930773873943
    friction: 0.6822646167327377
  grasp_force: 1.850883965647948
  sensor_noise: 1.8255746976777467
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
    magnitude: 3.8578240602964606
    onset: 0.5
    duration: 1.5490185443827735
    rise: 0.6194966015772481
    off_axis_deg: 9.941117896913273
    tremor: 0.0584549767278246
  label: down
  faults: []
- name: triangular_prism-down-7
  object:
    shape: triangular_prism
    mass: 0.4558904756552697
    friction: 0.6263891621509209
  grasp_force: 1.8449447430371646
  sensor_noise: 0.7360909063375844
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
    magnitude: 4.361841993964886
    onset: 0.5
    duration: 1.4551004452469591
    rise: 0.29175320892353845
    off_axis_deg: 17.646570408355082
    tremor: 0.026456667684423278
  label: down
  faults: []
- name: triangular_prism-down-8
  object:
    shape: triangular_prism
    mass: 0.23592961091727666
    friction: 1.495177122210688
  grasp_force: 1.7083218153615018
  sensor_noise: 0.918804608405797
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
    magnitude: 4.68553389365814
    onset: 0.5
    duration: 1.6570969655417795
    rise: 0.6517586376036332
    off_axis_deg: 17.528572575393667
    tremor: 0.01822568346813301
  label: down
  faults: []
- name: triangular_prism-down-9
  object:
    shape: triangular_prism
    mass: 0.28918820295590814
    friction: 0.7315462556148621
  grasp_force: 2.1460573326478425
  sensor_noise: 1.355349334586488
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
    magnitude: 4.796103129147575
    onset: 0.5
    duration: 1.1521139241296843
    rise: 0.2984473141229268
    off_axis_deg: 19.669811193576315
    tremor: 0.015391020211416171
  label: down
  faults: []
- name: triangular_prism-down-10
  object:
    shape: triangular_prism
    mass: 0.4045077830648947
    friction: 0.6745504139985752
  grasp_force: 2.212761578266535
  sensor_noise: 0.5320726250543385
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
    magnitude: 4.576613299733267
    onset: 0.5
    duration: 1.3615829957413215
    rise: 0.5220374355681294
    off_axis_deg: 13.831774665800614
    tremor: 0.04960396018562127
  label: down
  faults: []
- name: triangular_prism-down-11
  object:
    shape: triangular_prism
    mass: 0.4683878825664988
    friction: 1.2314571238247494
  grasp_force: 2.074048990737129
  sensor_noise: 1.8839626176982849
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
    magnitude: 2.86361694791242
    onset: 0.5
    duration: 1.6175167694267187
    rise: 0.5821672876319508
    off_axis_deg: 10.929216990696077
    tremor: 0.02387174717604359
  label: down
  faults: []
- name: triangular_prism-down-12
  object:
    shape: triangular_prism
    mass: 0.3442338685379444
    friction: 1.0796935614440826
  grasp_force: 1.9792644485659117
  sensor_noise: 1.1702450919527756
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
    magnitude: 1.8551225201246524
    onset: 0.5
    duration: 2.0789257275091115
    rise: 0.6897834318984085
    off_axis_deg: 19.496584055348862
    tremor: 0.07267854963165149
  label: down
  faults: []
- name: triangular_prism-down-13
  object:
    shape: triangular_prism
    mass: 0.3480667916739158
    friction: 0.9926488314894925
  grasp_force: 1.7523951204550596
  sensor_noise: 1.28441714822238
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
    magnitude: 1.1410259243936154
    onset: 0.5
    duration: 1.8994571813602685
    rise: 0.7276731119385016
    off_axis_deg: 5.299069385461128
    tremor: 0.06029617901380353
  label: down
  faults: []
- name: triangular_prism-down-14
  object:
    shape: triangular_prism
    mass: 0.2609708974577673
    friction: 1.0959782238732099
  grasp_force: 2.1758700811451095
  sensor_noise: 0.8671711834756273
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
    magnitude: 4.394201587711488
    onset: 0.5
    duration: 1.4593522159573145
    rise: 0.6592821105457223
    off_axis_deg: 14.982449050087357
    tremor: 0.03074907993214546
  label: down
  faults: []
- name: triangular_prism-down-15
  object:
    shape: triangular_prism
    mass: 0.37927012136724153
    friction: 1.0239511973764888
  grasp_force: 2.2146125685816562
  sensor_noise: 1.2021303311706173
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
    magnitude: 4.615914148337977
    onset: 0.5
    duration: 1.2894593922165276
    rise: 0.2106860116763798
    off_axis_deg: 5.233722143017399
    tremor: 0.041816559827760245
  label: down
  faults: []
- name: triangular_prism-down-16
  object:
    shape: triangular_prism
    mass: 0.19072246167918816
    friction: 0.7256871475858121
  grasp_force: 1.7856631512200396
  sensor_noise: 0.8863170092647981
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
    magnitude: 2.565664532893117
    onset: 0.5
    duration: 1.3390620188454854
    rise: 0.4933449911629686
    off_axis_deg: 12.727042033367372
    tremor: 0.05504126500699421
  label: down
  faults: []
- name: triangular_prism-down-17
  object:
    shape: triangular_prism
    mass: 0.4013989697546309
    friction: 0.9724192529269715
  grasp_force: 2.146939792430578
  sensor_noise: 1.5295464568550563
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
    magnitude: 1.0780699439384582
    onset: 0.5
    duration: 1.6170690227723226
    rise: 0.29204782154090364
    off_axis_deg: 1.1531277925556327
    tremor: 0.01009200787021693
  label: down
  faults: []
- name: triangular_prism-down-18
  object:
    shape: triangular_prism
    mass: 0.17305208232573702
    friction: 1.3145572628988202
  grasp_force: 1.8418378389553185
  sensor_noise: 1.4465620680060645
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
    magnitude: 3.5047733248315103
    onset: 0.5
    duration: 1.6129811248005215
    rise: 0.4253658015984686
    off_axis_deg: 12.292108593913682
    tremor: 0.030497820146040022
  label: down
  faults: []
- name: triangular_prism-down-19
  object:
    shape: triangular_prism
    mass: 0.30514758765241984
    friction: 0.5357739861037446
  grasp_force: 2.247674164646013
  sensor_noise: 1.5706691348307467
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
    magnitude: 2.7802015495113803
    onset: 0.5
    duration: 1.9314192108798922
    rise: 0.5363164423880191
    off_axis_deg: 1.1712141315201041
    tremor: 0.006065921383982102
  label: down
  faults: []
- name: triangular_prism-down-20
  object:
    shape: triangular_prism
    mass: 0.1669665218428394
    friction: 0.5578727206210619
  grasp_force: 1.7877462246176743
  sensor_noise: 1.0603207009858142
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
    magnitude: 1.7840239191575504
    onset: 0.5
    duration: 1.630688880909681
    rise: 0.3506076381955797
    off_axis_deg: 10.97744971950642
    tremor: 0.020369069357771136
  label: down
  faults: []
- name: triangular_prism-down-21
  object:
    shape: triangular_prism
    mass: 0.36178449543928276
    friction: 1.3683730205475948
  grasp_force: 1.918586373138422
  sensor_noise: 0.8807789805215419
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
    magnitude: 4.718688557150239
    onset: 0.5
    duration: 1.5687551425636932
    rise: 0.603600768624794
    off_axis_deg: 2.141517823273502
    tremor: 0.056267465405363454
  label: down
  faults: []
- name: triangular_prism-down-22
  object:
    shape: triangular_prism
    mass: 0.3090817616430519
    friction: 1.126629857706655
  grasp_force: 2.1669664008028295
  sensor_noise: 0.9250033122895489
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
    magnitude: 2.166999554526392
    onset: 0.5
    duration: 1.5803666027168837
    rise: 0.7513361926316366
    off_axis_deg: 11.304108049695724
    tremor: 0.0025529979630891297
  label: down
  faults: []
- name: triangular_prism-down-23
  object:
    shape: triangular_prism
    mass: 0.2527393593404471
    friction: 1.2168745845643634
  grasp_force: 1.938379859422686
  sensor_noise: 1.3287327804086817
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
    magnitude: 1.9310701394611494
    onset: 0.5
    duration: 1.3979698183169678
    rise: 0.3912276252757211
    off_axis_deg: 18.812230132098044
    tremor: 0.019239260866848608
  label: down
  faults: []
- name: triangular_prism-joint_grasp-0
  object:
    shape: triangular_prism
    mass: 0.42918633145836055
    friction: 0.6727389076315481
  grasp_force: 1.7478873934108228
  sensor_noise: 1.5170857157586524
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.26471171954753353
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05558432271110687
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-1
  object:
    shape: triangular_prism
    mass: 0.4097959306826476
    friction: 1.2366113080112853
  grasp_force: 1.8528711606614674
  sensor_noise: 1.0208039916738882
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3392820480441865
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08836088511708504
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-2
  object:
    shape: triangular_prism
    mass: 0.1452592749483778
    friction: 0.5905193744255016
  grasp_force: 1.9691738930912972
  sensor_noise: 1.00917464407355
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.39448514744267094
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03950116824480443
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-3
  object:
    shape: triangular_prism
    mass: 0.07121007613791444
    friction: 0.7665514981376703
  grasp_force: 2.122734055477729
  sensor_noise: 0.9521679300179805
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.45304422877737993
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09367408674634461
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-4
  object:
    shape: triangular_prism
    mass: 0.44813035733703066
    friction: 1.0641999475123218
  grasp_force: 2.1075892362886033
  sensor_noise: 1.4376047669460126
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.37898596837655485
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05680547257117764
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-5
  object:
    shape: triangular_prism
    mass: 0.22644142996743044
    friction: 0.6702743605801199
  grasp_force: 1.9935853118561224
  sensor_noise: 1.9277656652103463
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.37102826701289915
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04523480362848727
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-6
  object:
    shape: triangular_prism
    mass: 0.26646535877565963
    friction: 0.8695234398156746
  grasp_force: 2.262738311293348
  sensor_noise: 1.1483759508163165
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2795205939621808
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.051651275667109656
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-7
  object:
    shape: triangular_prism
    mass: 0.4240319181121149
    friction: 1.4517528771074093
  grasp_force: 2.130497468323899
  sensor_noise: 0.9061582386612703
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.23934183623571045
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05223796950794253
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-8
  object:
    shape: triangular_prism
    mass: 0.06546727329235041
    friction: 1.176196600966073
  grasp_force: 1.9170863764676929
  sensor_noise: 0.536435152596913
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3767175864400141
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03656831127451214
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-9
  object:
    shape: triangular_prism
    mass: 0.43492805405579044
    friction: 0.5729632292545013
  grasp_force: 2.1659251337313994
  sensor_noise: 0.6191083540357347
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3631189423978364
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.021657083169289288
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-10
  object:
    shape: triangular_prism
    mass: 0.4357004777904847
    friction: 0.9093077587279327
  grasp_force: 2.084139396615746
  sensor_noise: 1.3087464138538487
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.49787267795222656
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07921332862394233
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-11
  object:
    shape: triangular_prism
    mass: 0.390218855124544
    friction: 1.3688531638026247
  grasp_force: 1.831579758216475
  sensor_noise: 0.9545945343760256
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.10754102807257607
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.028039959819376466
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-12
  object:
    shape: triangular_prism
    mass: 0.4017352555550425
    friction: 1.2004462829760767
  grasp_force: 2.0998434986508796
  sensor_noise: 1.159483441381434
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28230950585063275
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.023327506848654533
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-13
  object:
    shape: triangular_prism
    mass: 0.48751300221760036
    friction: 0.7429300703501955
  grasp_force: 1.8414562843390656
  sensor_noise: 0.6649953092260343
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1108195005353593
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.026821443372710647
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-14
  object:
    shape: triangular_prism
    mass: 0.4971155712579507
    friction: 0.960747941046855
  grasp_force: 2.0931521395368886
  sensor_noise: 1.1759434143404932
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15897351180774746
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08243724934562084
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-15
  object:
    shape: triangular_prism
    mass: 0.32175300921993527
    friction: 1.066043273511589
  grasp_force: 1.74391628366463
  sensor_noise: 1.8975138167645738
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4423398241391102
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.059891731324304184
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-16
  object:
    shape: triangular_prism
    mass: 0.05832439947888965
    friction: 0.8065377219417295
  grasp_force: 2.1230402190098046
  sensor_noise: 1.1383297274455895
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.382911148490405
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06781778547158196
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-17
  object:
    shape: triangular_prism
    mass: 0.05123697321820423
    friction: 1.3259894918137802
  grasp_force: 1.8971530198596722
  sensor_noise: 1.61638349937942
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.18872930983424197
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06891311362075916
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-18
  object:
    shape: triangular_prism
    mass: 0.15201534340878667
    friction: 1.4299737175204512
  grasp_force: 1.9406430038140787
  sensor_noise: 1.9931778338357886
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3034700868414005
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.042072499477664976
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-19
  object:
    shape: triangular_prism
    mass: 0.3206239629751417
    friction: 1.2495505031490803
  grasp_force: 2.2758043961203995
  sensor_noise: 1.4922889430923119
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17873899042281263
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02714767526352416
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-20
  object:
    shape: triangular_prism
    mass: 0.30056278214131776
    friction: 1.4464559231038343
  grasp_force: 2.2439842250806135
  sensor_noise: 1.4523281529526937
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4542573301189249
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09615140301469359
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-21
  object:
    shape: triangular_prism
    mass: 0.37267309752926325
    friction: 1.46598286590849
  grasp_force: 2.2727383234580953
  sensor_noise: 1.276997479959968
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3546053100130292
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08370418057744987
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-22
  object:
    shape: triangular_prism
    mass: 0.10667509893434246
    friction: 1.3051808129583486
  grasp_force: 2.108808045659006
  sensor_noise: 0.5164372767965277
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3394411500917225
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04660734195940712
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-23
  object:
    shape: triangular_prism
    mass: 0.20413484171605883
    friction: 0.7548564546160869
  grasp_force: 2.187271225747227
  sensor_noise: 1.7319772248250125
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.43722716721827615
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08664586671097198
  label: joint_grasp
  faults: []
- name: triangular_prism-twist-0
  object:
    shape: triangular_prism
    mass: 0.1526690235828854
    friction: 0.5805871345778815
  grasp_force: 1.9174449834288478
  sensor_noise: 0.7523012140650196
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
    magnitude: 0.017741340135818316
    onset: 0.5
    duration: 0.8675891741868612
    rise: 0.22311751490359566
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-1
  object:
    shape: triangular_prism
    mass: 0.21614347092235559
    friction: 1.0805975692804952
  grasp_force: 1.7779540094030095
  sensor_noise: 1.5704341063422085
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
    magnitude: 0.03247567006824136
    onset: 0.5
    duration: 1.4508823058793119
    rise: 0.4881165395122229
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-2
  object:
    shape: triangular_prism
    mass: 0.42903318536108487
    friction: 0.5199469515698951
  grasp_force: 1.7661502315879074
  sensor_noise: 1.2079059461906494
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
    magnitude: 0.01883108115818479
    onset: 0.5
    duration: 1.1279015202918015
    rise: 0.217586074052199
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-3
  object:
    shape: triangular_prism
    mass: 0.34607348074279964
    friction: 1.1272265419146
  grasp_force: 2.1361761925250606
  sensor_noise: 0.8209914263180818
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
    magnitude: 0.025760030160599287
    onset: 0.5
    duration: 1.576348164707406
    rise: 0.38142503894070123
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-4
  object:
    shape: triangular_prism
    mass: 0.07199194342031595
    friction: 0.7108191163911336
  grasp_force: 2.080016036881219
  sensor_noise: 1.6869238610657407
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
    magnitude: 0.03400451573549932
    onset: 0.5
    duration: 1.362375522002499
    rise: 0.35656897003638816
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-5
  object:
    shape: triangular_prism
    mass: 0.2876007361281546
    friction: 0.9688175623413746
  grasp_force: 2.0613439293291904
  sensor_noise: 1.1634263360745993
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
    magnitude: 0.03439023901292209
    onset: 0.5
    duration: 1.232706325583118
    rise: 0.38004546039181186
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-6
  object:
    shape: triangular_prism
    mass: 0.3334427368314649
    friction: 1.3077379487796645
  grasp_force: 1.9157139202893225
  sensor_noise: 1.768592098429749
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
    magnitude: 0.026342300450271784
    onset: 0.5
    duration: 1.0468730239962396
    rise: 0.22916737084776473
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-7
  object:
    shape: triangular_prism
    mass: 0.3693138357249355
    friction: 0.9092406982155496
  grasp_force: 2.169455217174091
  sensor_noise: 1.9842567301205323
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
    magnitude: 0.017274125913468948
    onset: 0.5
    duration: 1.4081033315204459
    rise: 0.5841945965930959
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-8
  object:
    shape: triangular_prism
    mass: 0.0707865755113106
    friction: 1.2098466626240196
  grasp_force: 1.9085892806803484
  sensor_noise: 1.8417175521288476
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
    magnitude: 0.012163643167200283
    onset: 0.5
    duration: 1.6146029612012716
    rise: 0.5027280730596789
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-9
  object:
    shape: triangular_prism
    mass: 0.14871168538502233
    friction: 1.2919023613309197
  grasp_force: 1.7949982720321975
  sensor_noise: 1.3369523644772472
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
    magnitude: 0.026997832411797033
    onset: 0.5
    duration: 1.541386828393752
    rise: 0.4396734949490331
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-10
  object:
    shape: triangular_prism
    mass: 0.3102404194320316
    friction: 1.2054369657543198
  grasp_force: 2.0897652684167802
  sensor_noise: 1.5282152577572687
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
    magnitude: 0.024797054000431668
    onset: 0.5
    duration: 0.8387534786161956
    rise: 0.23411380978718332
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-11
  object:
    shape: triangular_prism
    mass: 0.11628974490506211
    friction: 1.0627236105236604
  grasp_force: 1.726803512426153
  sensor_noise: 1.0595489507198992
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
    magnitude: 0.013679485954543663
    onset: 0.5
    duration: 1.7004932977987997
    rise: 0.5775820284399041
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-12
  object:
    shape: triangular_prism
    mass: 0.05176164689958025
    friction: 1.1226243615562175
  grasp_force: 1.7280006020611791
  sensor_noise: 0.60330608041289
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
    magnitude: 0.016405290864828462
    onset: 0.5
    duration: 1.0023036200251427
    rise: 0.20853223325132175
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-13
  object:
    shape: triangular_prism
    mass: 0.24752192383030452
    friction: 0.5462544519610771
  grasp_force: 1.9388079098004618
  sensor_noise: 1.0214797775239655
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
    magnitude: 0.01752088197861224
    onset: 0.5
    duration: 1.6891583076109686
    rise: 0.5971581332435656
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-14
  object:
    shape: triangular_prism
    mass: 0.4252607585210906
    friction: 0.9601400449346736
  grasp_force: 2.2736799961409258
  sensor_noise: 0.7751876959899359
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
    magnitude: 0.035347851914364396
    onset: 0.5
    duration: 1.470793179880915
    rise: 0.5584780804488119
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-15
  object:
    shape: triangular_prism
    mass: 0.19712705074995818
    friction: 0.8402353935216291
  grasp_force: 2.0432018739873765
  sensor_noise: 0.7938670895250324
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
    magnitude: 0.026406865348097185
    onset: 0.5
    duration: 1.496163188013834
    rise: 0.4926423317965903
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-16
  object:
    shape: triangular_prism
    mass: 0.33944406121209
    friction: 0.6994608621732091
  grasp_force: 2.1598197751685477
  sensor_noise: 0.5323643554471298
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
    magnitude: 0.033113948928288506
    onset: 0.5
    duration: 1.5254021251627043
    rise: 0.47193946373079904
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-17
  object:
    shape: triangular_prism
    mass: 0.13321340282781463
    friction: 1.1161357513087289
  grasp_force: 2.159011365429799
  sensor_noise: 1.7430207740078898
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
    magnitude: 0.020810255092497253
    onset: 0.5
    duration: 1.2146725302428427
    rise: 0.43981736442044905
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-18
  object:
    shape: triangular_prism
    mass: 0.16544849505423365
    friction: 1.0964062091825295
  grasp_force: 2.276217040646557
  sensor_noise: 1.263380530067209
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
    magnitude: 0.010686616273688282
    onset: 0.5
    duration: 1.5891263242772873
    rise: 0.4429264260469876
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-19
  object:
    shape: triangular_prism
    mass: 0.06313380018193916
    friction: 1.3857265727600694
  grasp_force: 2.08770061709643
  sensor_noise: 0.9090167499137018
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
    magnitude: 0.023693295659424053
    onset: 0.5
    duration: 1.5985709262114383
    rise: 0.4344255426208644
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-20
  object:
    shape: triangular_prism
    mass: 0.24630080585712194
    friction: 0.7133991993800113
  grasp_force: 1.9739481796398413
  sensor_noise: 1.7157454225177509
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
    magnitude: 0.0283376583052977
    onset: 0.5
    duration: 1.3223200390444059
    rise: 0.4407108148294038
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-21
  object:
    shape: triangular_prism
    mass: 0.059541892211125186
    friction: 0.5981804006842262
  grasp_force: 2.17255403923213
  sensor_noise: 1.3241841693969112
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
    magnitude: 0.0337015363624792
    onset: 0.5
    duration: 1.2103730832337654
    rise: 0.38875889364502547
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-22
  object:
    shape: triangular_prism
    mass: 0.3090886700797155
    friction: 1.4092144233466382
  grasp_force: 2.28616046146843
  sensor_noise: 1.31493292654052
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
    magnitude: 0.0103427303158887
    onset: 0.5
    duration: 0.9234562042683063
    rise: 0.20059770624904114
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-23
  object:
    shape: triangular_prism
    mass: 0.4604114219743894
    friction: 1.062585221808539
  grasp_force: 1.7372670783974518
  sensor_noise: 1.9647726266660492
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
    magnitude: 0.020608431953036403
    onset: 0.5
    duration: 1.2477409210845054
    rise: 0.40866966919632064
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-bump-0
  object:
    shape: triangular_prism
    mass: 0.45681991584552684
    friction: 0.5221029448577276
  grasp_force: 1.7081217978006458
  sensor_noise: 0.8897964255448001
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
    magnitude: 7.391640653626622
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
    mass: 0.09955061826108096
    friction: 1.0982636987750785
  grasp_force: 1.9309320605650881
  sensor_noise: 1.9021144484434995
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
    magnitude: 8.900755238682397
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
    mass: 0.3633174545838821
    friction: 0.8997386759484357
  grasp_force: 2.007526811984406
  sensor_noise: 0.8059552739778987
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
    magnitude: 8.652531514280845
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
    mass: 0.13851012832352758
    friction: 1.0133739406878293
  grasp_force: 2.0772095097931844
  sensor_noise: 1.2920450250419042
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
    magnitude: 7.750533836690755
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
    mass: 0.2801528859042365
    friction: 0.9845450783062704
  grasp_force: 1.928045072154339
  sensor_noise: 1.4385402837949792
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
    magnitude: 5.048892114794536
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
    mass: 0.4465158115796655
    friction: 0.7444654161684193
  grasp_force: 2.230349241414023
  sensor_noise: 0.5593908432212087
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
    magnitude: 8.104646894018144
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
    mass: 0.4516711174939465
    friction: 1.4750128547612804
  grasp_force: 1.9674590491242663
  sensor_noise: 0.773848997135351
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
    magnitude: 3.2344161419858914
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
    mass: 0.23205361074557201
    friction: 0.5452598606240978
  grasp_force: 1.7723962007451086
  sensor_noise: 0.6989608302429432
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
    magnitude: 3.4590778530414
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
    mass: 0.0667815072582246
    friction: 1.0812937124536721
  grasp_force: 2.260662567553194
  sensor_noise: 0.9764034664502173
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
    magnitude: 8.9839922444956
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
    mass: 0.21400178191610397
    friction: 0.9136274893405159
  grasp_force: 1.8857922952328625
  sensor_noise: 1.397752867889754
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
    magnitude: 9.088082422952567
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
    mass: 0.34498370275182105
    friction: 1.0463670446433548
  grasp_force: 2.2139708139112404
  sensor_noise: 1.6334202051824962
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
    magnitude: 8.80122860730526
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
    mass: 0.2804147238103145
    friction: 0.9089514064062312
  grasp_force: 2.054901667059175
  sensor_noise: 0.7476040230629628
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
    magnitude: 5.760330009819027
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
    mass: 0.05996646253964888
    friction: 1.469309026051545
  grasp_force: 2.047737366341583
  sensor_noise: 1.6835619629325205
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
    magnitude: 5.54511477477275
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
    mass: 0.07785227675044767
    friction: 1.3632258558906636
  grasp_force: 1.8994382631527826
  sensor_noise: 0.7972828000746426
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
    magnitude: 8.3890880784551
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
    mass: 0.21914600829219
    friction: 0.9147626177668522
  grasp_force: 2.0975181069794577
  sensor_noise: 0.8349252910331346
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
    magnitude: 7.695053452387339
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
    mass: 0.4958906283540497
    friction: 0.9418114235691514
  grasp_force: 2.179589895253172
  sensor_noise: 1.8383568052450272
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
    magnitude: 4.121582850500478
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-16
  object:
    shape: triangular_prism
    mass: 0.1814374806668408
    friction: 0.8787352603306992
  grasp_force: 2.2176621700081824
  sensor_noise: 0.7623301353107049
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
    magnitude: 8.444781911555005
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-17
  object:
    shape: triangular_prism
    mass: 0.24790093224930926
    friction: 0.7577662018773594
  grasp_force: 2.1692716651479795
  sensor_noise: 1.6084833689149913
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
    magnitude: 5.815574919255896
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-18
  object:
    shape: triangular_prism
    mass: 0.10616803381174317
    friction: 0.7127360506642892
  grasp_force: 2.041983242255642
  sensor_noise: 1.896906048264812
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
    magnitude: 9.653757869250153
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-19
  object:
    shape: triangular_prism
    mass: 0.05190236177139532
    friction: 0.8357536906926845
  grasp_force: 1.8482083331018684
  sensor_noise: 1.3348606823163598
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
    magnitude: 8.35892451945113
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-20
  object:
    shape: triangular_prism
    mass: 0.10814855468460265
    friction: 1.3338897093382127
  grasp_force: 2.155793813855957
  sensor_noise: 1.5428793283423297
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
    magnitude: 4.6306234010006
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-21
  object:
    shape: triangular_prism
    mass: 0.2955398297023908
    friction: 0.6182465638743971
  grasp_force: 1.743171090452591
  sensor_noise: 0.8415171715628753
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
    magnitude: 8.838831708030266
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-22
  object:
    shape: triangular_prism
    mass: 0.11138210277095434
    friction: 0.7151109782381037
  grasp_force: 2.0392000739634315
  sensor_noise: 1.4402760521430018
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
    magnitude: 7.578015169938464
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-23
  object:
    shape: triangular_prism
    mass: 0.2754841342375849
    friction: 1.4116678637420375
  grasp_force: 2.18691137660379
  sensor_noise: 1.7553722413375685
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
    magnitude: 9.992313217840053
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
    mass: 0.4990846602212745
    friction: 0.6390323982206078
  grasp_force: 2.153909038849668
  sensor_noise: 1.5974634674756376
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
    magnitude: 6.906396705373492
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.294653821219793
    tremor: 0.028244665880182627
    rate: 4.9700139921153
  label: back
  faults: []
- name: triangular_prism-insist-1
  object:
    shape: triangular_prism
    mass: 0.20553059810455243
    friction: 1.4343882321673287
  grasp_force: 2.066809982567823
  sensor_noise: 1.4385746181718275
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
    magnitude: 7.023343461491642
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.8948601667668328
    tremor: 0.018952465579711343
    rate: 6.845878179049564
  label: back
  faults: []
- name: triangular_prism-insist-2
  object:
    shape: triangular_prism
    mass: 0.28914549513543714
    friction: 0.7272219801809666
  grasp_force: 2.1296901513437576
  sensor_noise: 0.7061547059974174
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
    magnitude: 6.40865035981929
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.4374934310119
    tremor: 0.05622668087620308
    rate: 7.251528036345032
  label: back
  faults: []
- name: triangular_prism-insist-3
  object:
    shape: triangular_prism
    mass: 0.26825276892638766
    friction: 1.3105058723328937
  grasp_force: 1.7044097327408079
  sensor_noise: 1.8865515149135434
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
    magnitude: 5.263645703959134
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.27514147156864
    tremor: 0.03973030196616966
    rate: 3.880436553988649
  label: back
  faults: []
- name: triangular_prism-insist-4
  object:
    shape: triangular_prism
    mass: 0.3860870221356834
    friction: 1.221548426089408
  grasp_force: 1.8677796448428046
  sensor_noise: 0.9859574937825564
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
    magnitude: 4.508080503420359
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.159101360824307
    tremor: 0.04005041890056453
    rate: 2.4509074655217065
  label: back
  faults: []
- name: triangular_prism-insist-5
  object:
    shape: triangular_prism
    mass: 0.13000289529915698
    friction: 1.2217490114452447
  grasp_force: 2.053143097552742
  sensor_noise: 0.8089440289172537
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
    magnitude: 4.01572934536885
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.34486185847226
    tremor: 0.051428283237560074
    rate: 2.902972811572428
  label: back
  faults: []
- name: triangular_prism-insist-6
  object:
    shape: triangular_prism
    mass: 0.26320247946642583
    friction: 0.5555322520400076
  grasp_force: 1.7412857485123125
  sensor_noise: 1.989032851284871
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
    magnitude: 4.47774366661187
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.7749133319243882
    tremor: 0.04204273626599155
    rate: 6.800826557340753
  label: back
  faults: []
- name: triangular_prism-insist-7
  object:
    shape: triangular_prism
    mass: 0.389968265600635
    friction: 0.9265725677246257
  grasp_force: 1.7409138105296886
  sensor_noise: 0.6473545914823042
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
    magnitude: 6.151622093899564
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.354089069851966
    tremor: 0.018728905603157868
    rate: 8.206644142062494
  label: back
  faults: []
- name: triangular_prism-insist-8
  object:
    shape: triangular_prism
    mass: 0.09109426984925154
    friction: 1.477846592134747
  grasp_force: 2.102970821473439
  sensor_noise: 1.1642524370109164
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
    magnitude: 6.478920787070122
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.673584969035428
    tremor: 0.0313861265936346
    rate: 3.823672376763705
  label: back
  faults: []
- name: triangular_prism-insist-9
  object:
    shape: triangular_prism
    mass: 0.38778733816582456
    friction: 0.5208386574791274
  grasp_force: 1.7201390864012889
  sensor_noise: 0.7625912128640182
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
    magnitude: 4.824807392879832
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.44152667874157
    tremor: 0.05359486733228189
    rate: 9.685116203933317
  label: back
  faults: []
- name: triangular_prism-insist-10
  object:
    shape: triangular_prism
    mass: 0.15586998236699706
    friction: 1.3295672861467507
  grasp_force: 2.0641136863070493
  sensor_noise: 1.9665318345967826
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
    magnitude: 6.731695467297766
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.176594641517834
    tremor: 0.04330951898878012
    rate: 5.167282239010287
  label: back
  faults: []
- name: triangular_prism-insist-11
  object:
    shape: triangular_prism
    mass: 0.221861513775314
    friction: 1.3847120689944232
  grasp_force: 2.222036955042391
  sensor_noise: 1.4603877015240696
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
    magnitude: 7.85976223128413
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.022028767549275
    tremor: 0.04795014767563594
    rate: 5.798919528795803
  label: back
  faults: []
- name: triangular_prism-insist-12
  object:
    shape: triangular_prism
    mass: 0.23140847732795294
    friction: 1.3316929749643118
  grasp_force: 2.2236166487826354
  sensor_noise: 1.728195986884497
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
    magnitude: 6.814752220624919
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.144706687014644
    tremor: 0.02981162862393597
    rate: 9.982601622722271
  label: back
  faults: []
- name: triangular_prism-insist-13
  object:
    shape: triangular_prism
    mass: 0.42118792804329414
    friction: 0.7901015005651975
  grasp_force: 2.1894868182963774
  sensor_noise: 1.1469104891751354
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
    magnitude: 4.703492967984677
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.402516842775896
    tremor: 0.01382563025313611
    rate: 2.0083399561386317
  label: back
  faults: []
- name: triangular_prism-insist-14
  object:
    shape: triangular_prism
    mass: 0.4533172058712423
    friction: 0.7357495726460884
  grasp_force: 2.108120523327699
  sensor_noise: 0.7547425502393396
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
    magnitude: 6.869684377799839
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.918608591124994
    tremor: 0.05628976226568761
    rate: 6.435700897275137
  label: back
  faults: []
- name: triangular_prism-insist-15
  object:
    shape: triangular_prism
    mass: 0.37667357368959364
    friction: 1.1238030367932597
  grasp_force: 2.1124936261836043
  sensor_noise: 0.6874135107375543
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
    magnitude: 6.636875844746729
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.536123300682554
    tremor: 0.03929792429999271
    rate: 9.532101540157829
  label: back
  faults: []
- name: triangular_prism-insist-16
  object:
    shape: triangular_prism
    mass: 0.06479258652936981
    friction: 0.6060777007877607
  grasp_force: 1.9209062622877227
  sensor_noise: 1.3312176622929168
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
    magnitude: 5.96371874729101
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.60059662764876
    tremor: 0.02357543999117963
    rate: 8.051140373476672
  label: back
  faults: []
- name: triangular_prism-insist-17
  object:
    shape: triangular_prism
    mass: 0.268933246069753
    friction: 1.3824756513895133
  grasp_force: 2.280146460765638
  sensor_noise: 0.8666967950189144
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
    magnitude: 7.085116870072729
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.9148452085770793
    tremor: 0.05936975592395961
    rate: 6.69715563502583
  label: back
  faults: []
- name: triangular_prism-insist-18
  object:
    shape: triangular_prism
    mass: 0.17245174632321128
    friction: 1.1237612238735633
  grasp_force: 2.10889447023752
  sensor_noise: 1.339969614534001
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
    magnitude: 5.613144963464308
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.838763262079786
    tremor: 0.004450218574560872
    rate: 7.942252362039667
  label: back
  faults: []
- name: triangular_prism-insist-19
  object:
    shape: triangular_prism
    mass: 0.06592475916191215
    friction: 0.5457511833346855
  grasp_force: 1.85075920733771
  sensor_noise: 1.9842887851628244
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
    magnitude: 6.982901250562222
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.5167024974507095
    tremor: 0.016197560472632617
    rate: 3.01783680680359
  label: back
  faults: []
- name: triangular_prism-insist-20
  object:
    shape: triangular_prism
    mass: 0.16353277980877737
    friction: 0.5250239217914592
  grasp_force: 1.7442142194602726
  sensor_noise: 0.777564221364865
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
    magnitude: 6.756801278410155
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.366346267244065
    tremor: 0.029736624254247043
    rate: 3.865113814079627
  label: back
  faults: []
- name: triangular_prism-insist-21
  object:
    shape: triangular_prism
    mass: 0.3796021253056207
    friction: 0.7529399712679532
  grasp_force: 2.2533939333832684
  sensor_noise: 0.94943160095299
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
    magnitude: 7.464186764942715
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.28528357466833
    tremor: 0.044692639191619865
    rate: 7.56479879625223
  label: back
  faults: []
- name: triangular_prism-insist-22
  object:
    shape: triangular_prism
    mass: 0.3927770106056367
    friction: 1.4041942711982167
  grasp_force: 1.7571664466103982
  sensor_noise: 1.2301618961729854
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
    magnitude: 7.79138334826645
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.442747241490844
    tremor: 0.023280657463538263
    rate: 7.342786594184313
  label: back
  faults: []
- name: triangular_prism-insist-23
  object:
    shape: triangular_prism
    mass: 0.36864905949740756
    friction: 1.260433784651568
  grasp_force: 2.077182842749796
  sensor_noise: 1.202635554416744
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
    magnitude: 4.626998746691891
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.751409526011406
    tremor: 0.04714440178031614
    rate: 5.77545746457385
  label: back
  faults: []
- name: triangular_prism-approach-0
  object:
    shape: triangular_prism
    mass: 0.15736923945996367
    friction: 1.362154282135993
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1576158584464886
    displacement:
    - -0.3214060841181484
    - 0.13867946357404826
    - -0.23245546863966565
    turn_deg:
    - -0.05986036391073339
    - -0.07384240589443103
    - -47.781572635722476
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.04743365525521
    onset: 2.45939953117895
    duration: 1.9183955494458973
    rise: 0.6525856601958264
    off_axis_deg: 5.342745574468115
    tremor: 0.07245591368308504
  label: approach
  faults: []
- name: triangular_prism-approach-1
  object:
    shape: triangular_prism
    mass: 0.4107467468945009
    friction: 0.5917662738259516
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8728105763381302
    displacement:
    - -0.1304114371243679
    - 0.22374896106070732
    - 0.06253122100789754
    turn_deg:
    - -0.7832633135096375
    - -2.4684466499970297
    - -9.010395535918889
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.915989695945996
    onset: 2.3580091328896007
    duration: 1.7378593240863318
    rise: 0.7489744865952745
    off_axis_deg: 10.679483390852294
    tremor: 0.010292973645463822
  label: approach
  faults: []
- name: triangular_prism-approach-2
  object:
    shape: triangular_prism
    mass: 0.4796436281018593
    friction: 0.9102159281454398
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7630544363455559
    displacement:
    - 0.03398603264030831
    - 0.27986122974223315
    - -0.20057289590848534
    turn_deg:
    - 8.459533827107295
    - -13.071093093603904
    - -29.631969460994796
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.141897745820258
    duration: 2.1150783191911415
    rise: 0.7870986028797671
    off_axis_deg: 8.824314680372105
    tremor: 0.041198885170357226
  label: approach
  faults: []
- name: triangular_prism-approach-3
  object:
    shape: triangular_prism
    mass: 0.32623404804005574
    friction: 0.5291360344672478
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.5969495487705514
    displacement:
    - -0.09034283526703873
    - -0.21013315936570012
    - 0.014075610173190624
    turn_deg:
    - 7.121448738919895
    - 16.20928622791302
    - 43.186768101606276
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.614654125695271
    onset: 1.528880076279229
    duration: 2.232087409659926
    rise: 0.7479352578140606
    off_axis_deg: 16.283185853503962
    tremor: 0.052486226650947966
  label: approach
  faults: []
- name: triangular_prism-approach-4
  object:
    shape: triangular_prism
    mass: 0.2276317235119807
    friction: 1.058570251223916
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8435656141396443
    displacement:
    - -0.19222805128919038
    - 0.39554593370858043
    - -0.05297901492025023
    turn_deg:
    - 0.02309177742904252
    - -0.08212317479631757
    - -68.37689707367277
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7392091673079273
    onset: 1.7537114210256832
    duration: 1.7062471408127982
    rise: 0.40268225049332074
    off_axis_deg: 18.278044448060385
    tremor: 0.019941719555816625
  label: approach
  faults: []
- name: triangular_prism-approach-5
  object:
    shape: triangular_prism
    mass: 0.12722007573949962
    friction: 1.0897504382761651
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9691131894546746
    displacement:
    - 0.26942220097733427
    - -0.37741526847553974
    - -0.24157302621332236
    turn_deg:
    - 16.64916987316553
    - 16.218976807678924
    - 58.67331281976061
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.867617027905355
    onset: 1.678725132776083
    duration: 1.6279760577258386
    rise: 0.7963918810834725
    off_axis_deg: 10.452408149204897
    tremor: 0.004046521947391986
  label: approach
  faults: []
- name: triangular_prism-approach-6
  object:
    shape: triangular_prism
    mass: 0.16333088672975193
    friction: 1.1575418495267533
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7303183290564979
    displacement:
    - 0.013467562276284983
    - 0.19043108713990636
    - -0.10432374232122228
    turn_deg:
    - -7.743057609086256
    - -12.21104992573761
    - -62.70682144460055
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.655188134202623
    onset: 1.2467425800935343
    duration: 2.0110942258730558
    rise: 0.6989098096333274
    off_axis_deg: 0.4505426026220083
    tremor: 0.05985224405466858
  label: approach
  faults: []
- name: triangular_prism-approach-7
  object:
    shape: triangular_prism
    mass: 0.4774217269832712
    friction: 1.3777167064161344
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.5967718124110359
    displacement:
    - -0.03994110371857455
    - 0.02135322944932859
    - -0.23432357794774036
    turn_deg:
    - -9.69143346618767
    - 16.905787807002145
    - 55.39325735740863
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.9192603271038464
    duration: 1.77352998312518
    rise: 0.6789590087121542
    off_axis_deg: 0.49595149858550513
    tremor: 0.04857038233926892
  label: approach
  faults: []
- name: triangular_prism-approach-8
  object:
    shape: triangular_prism
    mass: 0.40525825977058333
    friction: 1.202216935183014
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8741797675252694
    displacement:
    - -0.16676763469393038
    - 0.4607467254772269
    - 0.16564975198217352
    turn_deg:
    - 2.6885069485550686
    - -11.036720535720336
    - 77.96144872210519
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.772797106984989
    onset: 1.7630284057447794
    duration: 1.6478297257334265
    rise: 0.4119711422017981
    off_axis_deg: 16.165289141150566
    tremor: 0.02346588255079018
  label: approach
  faults: []
- name: triangular_prism-approach-9
  object:
    shape: triangular_prism
    mass: 0.40100495358729477
    friction: 1.3673305842654084
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.097246707703819
    displacement:
    - -0.4454062779582822
    - -0.10545927904106601
    - 0.03236996865524466
    turn_deg:
    - 2.291778728402072
    - -2.837646567930691
    - 21.23973297393532
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.23681262017418
    duration: 1.7543835624919948
    rise: 0.7546971082891394
    off_axis_deg: 10.14786480552013
    tremor: 0.07168888076787479
  label: approach
  faults: []
- name: triangular_prism-approach-10
  object:
    shape: triangular_prism
    mass: 0.2632689314502586
    friction: 0.6271443165944798
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0133639843921383
    displacement:
    - 0.13619883850686018
    - -0.49071120093479126
    - -0.02115850990332742
    turn_deg:
    - 7.333394702776656
    - 6.533975127616746
    - -73.81201126508947
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.989385623921137
    onset: 2.066165365812033
    duration: 2.10264908336086
    rise: 0.675654754021685
    off_axis_deg: 5.698885016551374
    tremor: 0.01692606162121332
  label: approach
  faults: []
- name: triangular_prism-approach-11
  object:
    shape: triangular_prism
    mass: 0.40057663276170813
    friction: 1.1568149340996359
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9544202155549075
    displacement:
    - 0.20558893860005423
    - -0.27493515170731087
    - -0.3843267732525727
    turn_deg:
    - 1.3766630973250986
    - 8.313520100424276
    - 42.15441405645697
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.072466441862597
    onset: 2.2720423729001555
    duration: 1.8334935764787121
    rise: 0.3779668290661639
    off_axis_deg: 13.152975539809953
    tremor: 0.009294063239911532
  label: approach
  faults: []
- name: triangular_prism-approach-12
  object:
    shape: triangular_prism
    mass: 0.3528622828624632
    friction: 0.5103004474890386
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9741341728757139
    displacement:
    - 0.07694508182928676
    - 0.45402779076902966
    - 0.13495351178562492
    turn_deg:
    - 2.8961799925449743
    - -14.282283868968939
    - -51.28690423041252
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.402537387123163
    onset: 1.9893340050377195
    duration: 1.4940570936211612
    rise: 0.5112923176219342
    off_axis_deg: 13.404136253779749
    tremor: 0.005897305570326123
  label: approach
  faults: []
- name: triangular_prism-approach-13
  object:
    shape: triangular_prism
    mass: 0.40588592686909086
    friction: 1.4131502183684574
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8880568440382093
    displacement:
    - -0.08572733698721656
    - 0.15964289640893717
    - -0.4586498713218645
    turn_deg:
    - -7.199987447834993
    - 11.828946979479454
    - 81.25510111212199
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8700863240894066
    onset: 1.714470297392381
    duration: 1.6795982718776696
    rise: 0.34136445950045813
    off_axis_deg: 1.9646414749078223
    tremor: 0.005206037693809593
  label: approach
  faults: []
- name: triangular_prism-approach-14
  object:
    shape: triangular_prism
    mass: 0.1590090358244945
    friction: 1.4944256274562888
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0786774982838276
    displacement:
    - 0.1484246002680976
    - 0.40266271746617066
    - 0.24732545871177794
    turn_deg:
    - 6.203958574238619
    - -25.170633454668963
    - -36.175905895072454
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1937478870891165
    onset: 2.4344754496663903
    duration: 1.9672001426877466
    rise: 0.5839441201051523
    off_axis_deg: 7.0593355595672325
    tremor: 0.07151616686834644
  label: approach
  faults: []
- name: triangular_prism-approach-15
  object:
    shape: triangular_prism
    mass: 0.22668043468371185
    friction: 1.0486732322714327
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8104817777092972
    displacement:
    - 0.20736907399216745
    - -0.011617526450448515
    - 0.057726188960610304
    turn_deg:
    - 7.448023655155395
    - -23.529614944095893
    - -67.40835914387458
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.2306483884383965
    onset: 2.259173868024063
    duration: 1.7921421747564628
    rise: 0.41945393922916885
    off_axis_deg: 2.1917010760931266
    tremor: 0.015736062290018928
  label: approach
  faults: []
- name: triangular_prism-approach-16
  object:
    shape: triangular_prism
    mass: 0.09977960911377495
    friction: 0.8437794303701077
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2028677216572472
    displacement:
    - -0.3520164052884663
    - -0.3944680888047439
    - 0.0888489077723138
    turn_deg:
    - 3.1173713495743165
    - -8.090691854952256
    - -48.48266265725132
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.515505855847483
    onset: 2.256597217739128
    duration: 2.1949685606205662
    rise: 0.7709375686647768
    off_axis_deg: 0.6658112004814609
    tremor: 0.028489675839899507
  label: approach
  faults: []
- name: triangular_prism-approach-17
  object:
    shape: triangular_prism
    mass: 0.23028185499826553
    friction: 0.5395956665258693
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.885600814073377
    displacement:
    - -0.4136979341687857
    - 0.1086484408590949
    - -0.014368589678568336
    turn_deg:
    - -10.540933806961002
    - -1.4414251418374069
    - -40.47775250650166
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0853324610807853
    onset: 1.8900838252540022
    duration: 1.4644858387853472
    rise: 0.37004371216193044
    off_axis_deg: 12.84527731787227
    tremor: 0.058233084878639305
  label: approach
  faults: []
- name: triangular_prism-approach-18
  object:
    shape: triangular_prism
    mass: 0.3848120079263042
    friction: 1.0683218230049154
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8725447730941498
    displacement:
    - 0.3508292966183768
    - -0.01903829727947214
    - -0.32442189438778174
    turn_deg:
    - 6.4256127416861615
    - 0.3374625910590263
    - -85.47951837196094
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8805078866925433
    duration: 1.5825782470912264
    rise: 0.27674832602088495
    off_axis_deg: 3.3257576930271138
    tremor: 0.07282941251547306
  label: approach
  faults: []
- name: triangular_prism-approach-19
  object:
    shape: triangular_prism
    mass: 0.06110654915433033
    friction: 1.133886156616462
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7176628398874544
    displacement:
    - 0.08858453971681149
    - -0.2748973960864693
    - 0.06474854045404428
    turn_deg:
    - -7.628923868182378
    - 8.989915900747484
    - -78.3817903390347
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.496275251620174
    onset: 1.584613927440198
    duration: 1.7162525556245636
    rise: 0.7264031865321141
    off_axis_deg: 16.929855408047242
    tremor: 0.01198479551944999
  label: approach
  faults: []
- name: triangular_prism-approach-20
  object:
    shape: triangular_prism
    mass: 0.1553625071329475
    friction: 1.2990941120850796
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8700750098960895
    displacement:
    - 0.10430707196743601
    - 0.2059196375490241
    - -0.22105237061159966
    turn_deg:
    - 7.360328001634881
    - 21.834256555352752
    - 50.419487121870134
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.2951873708215045
    onset: 1.8629941803550185
    duration: 2.0262299865945623
    rise: 0.7180107355607308
    off_axis_deg: 5.824211812203746
    tremor: 0.06388970464759774
  label: approach
  faults: []
- name: triangular_prism-approach-21
  object:
    shape: triangular_prism
    mass: 0.0679236100222973
    friction: 0.7489349333141908
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2447613812736502
    displacement:
    - 0.5403185794659738
    - 0.06957652383821522
    - 0.21303847105916793
    turn_deg:
    - -20.42781733161693
    - -3.0324909490609597
    - -4.095091688252282
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9926190892453053
    onset: 2.1195162029657313
    duration: 1.1228558814964602
    rise: 0.32239391211312474
    off_axis_deg: 8.429463224620104
    tremor: 0.04248730631056419
  label: approach
  faults: []
- name: triangular_prism-approach-22
  object:
    shape: triangular_prism
    mass: 0.482499363196315
    friction: 1.4905120915233923
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0794856939507225
    displacement:
    - 0.3377174696375535
    - -0.38507302897184525
    - -0.21299538592249265
    turn_deg:
    - -4.06120834834493
    - 8.929880281776047
    - -65.40080299427356
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.927375499003088
    onset: 1.763849132570396
    duration: 1.4782293830976485
    rise: 0.3766763582258881
    off_axis_deg: 5.67232211017338
    tremor: 0.014431476477072484
  label: approach
  faults: []
- name: triangular_prism-approach-23
  object:
    shape: triangular_prism
    mass: 0.19387974659851542
    friction: 0.9521507576663365
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2052393586695105
    displacement:
    - 0.3587507758210758
    - 0.44855267359589607
    - 0.02571837362080661
    turn_deg:
    - -9.091688724308497
    - 2.287332343601851
    - 72.81064297732422
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.2410065356995554
    duration: 1.7929091076964854
    rise: 0.5953514540181342
    off_axis_deg: 6.472776967712086
    tremor: 0.04355313710171794
  label: approach
  faults: []
- name: triangular_prism-sequence-front-up
  object:
    shape: triangular_prism
    mass: 0.17377670681140384
    friction: 1.430333733649068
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
    magnitude: 4.1744415837749695
    onset: 0.5
    duration: 2.087506766107723
    rise: 0.7511333713223647
    off_axis_deg: 0.8355596984595914
    tremor: 0.04980214122372026
  - kind: pull
    direction: up
    magnitude: 3.635344909864748
    onset: 3.387506766107723
    duration: 1.8833786382325997
    rise: 0.5354863759533256
    off_axis_deg: 15.271519408062165
    tremor: 0.06378466792733965
  - kind: pull
    direction: back
    magnitude: 4.9251391753754294
    onset: 6.070885404340323
    duration: 1.5526387964121313
    rise: 0.507346566391204
    off_axis_deg: 12.00873484528542
    tremor: 0.07878039836824748
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-down
  object:
    shape: triangular_prism
    mass: 0.25283539469201083
    friction: 1.0613809488671118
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
    magnitude: 2.5445290986511284
    onset: 0.5
    duration: 1.4146463228380912
    rise: 0.2522019297537036
    off_axis_deg: 16.765895192262295
    tremor: 0.060288251038529826
  - kind: pull
    direction: down
    magnitude: 4.2146294904307275
    onset: 2.7146463228380915
    duration: 1.6621842603875894
    rise: 0.6991239412856085
    off_axis_deg: 11.476660434589078
    tremor: 0.01873479755322884
  - kind: pull
    direction: back
    magnitude: 4.706577242750333
    onset: 5.176830583225681
    duration: 1.1952313713234308
    rise: 0.370110643312511
    off_axis_deg: 3.2524795801191853
    tremor: 0.04169552680228479
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-twist
  object:
    shape: triangular_prism
    mass: 0.36314554608930183
    friction: 1.1031008257808717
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
    magnitude: 1.3844185615907074
    onset: 0.5
    duration: 1.9515570281337515
    rise: 0.717412432432406
    off_axis_deg: 1.6784729162845369
    tremor: 0.07866955990395041
  - kind: torque
    axis: -yaw
    magnitude: 0.03326674924292072
    onset: 3.2515570281337514
    duration: 1.4383319494125288
    rise: 0.3023252696964916
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.71963942287643
    onset: 5.48988897754628
    duration: 2.0873909391734218
    rise: 0.6996607336886598
    off_axis_deg: 13.001405898518321
    tremor: 0.00250224565891652
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-bump
  object:
    shape: triangular_prism
    mass: 0.17016719421867088
    friction: 0.9955129052888043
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
    magnitude: 1.4645967233637966
    onset: 0.5
    duration: 1.7648973890184472
    rise: 0.6933534912657936
    off_axis_deg: 1.4520870669132835
    tremor: 0.020436008414828385
  - kind: impulse
    direction: up
    magnitude: 5.777054173079723
    onset: 3.064897389018447
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.190142635802667
    onset: 3.8848973890184473
    duration: 1.9359123366994453
    rise: 0.5610398602252642
    off_axis_deg: 1.5153334729858225
    tremor: 0.050693400835165534
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-front
  object:
    shape: triangular_prism
    mass: 0.3498995074899977
    friction: 1.054913438664488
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
    magnitude: 3.4026343265930863
    onset: 0.5
    duration: 2.1934709622405455
    rise: 0.7388712981411032
    off_axis_deg: 3.0182306295568084
    tremor: 0.027388597400716082
  - kind: pull
    direction: front
    magnitude: 2.1840985389747103
    onset: 3.4934709622405453
    duration: 1.9585432267045162
    rise: 0.45928674590567653
    off_axis_deg: 0.819742732283002
    tremor: 0.01933770059251665
  - kind: pull
    direction: back
    magnitude: 3.729324029716338
    onset: 6.252014188945061
    duration: 1.6480951014534573
    rise: 0.5100194744164339
    off_axis_deg: 7.384801932111113
    tremor: 0.06059230433906638
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-down
  object:
    shape: triangular_prism
    mass: 0.4996693245626688
    friction: 0.8882694641600775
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
    magnitude: 2.270669381002798
    onset: 0.5
    duration: 1.8325171775187155
    rise: 0.4304256145461242
    off_axis_deg: 2.067922493285659
    tremor: 0.02665013040111677
  - kind: pull
    direction: down
    magnitude: 2.791605552605838
    onset: 3.1325171775187153
    duration: 1.6874371242434907
    rise: 0.2656566631228352
    off_axis_deg: 2.6626213460056336
    tremor: 0.005087714318015558
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.619954301762205
    duration: 1.9148256725456831
    rise: 0.5530633401275015
    off_axis_deg: 17.15155220759958
    tremor: 0.05857290608705288
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-twist
  object:
    shape: triangular_prism
    mass: 0.2222785777181407
    friction: 0.5042634227843601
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
    magnitude: 2.035084857218034
    onset: 0.5
    duration: 1.3429073121006265
    rise: 0.22720686541012888
    off_axis_deg: 9.401334959043076
    tremor: 0.0732797881517283
  - kind: torque
    axis: -roll
    magnitude: 0.017839497027888576
    onset: 2.6429073121006263
    duration: 1.5361832147488204
    rise: 0.34164623363200164
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.6492333288152263
    onset: 4.979090526849446
    duration: 1.8610806150600325
    rise: 0.3821685972745531
    off_axis_deg: 12.62124542215066
    tremor: 0.02697007461167389
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-bump
  object:
    shape: triangular_prism
    mass: 0.12444311684754512
    friction: 0.9757532155369522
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
    magnitude: 3.2805630485946824
    onset: 0.5
    duration: 1.5227322849895792
    rise: 0.2518727250774368
    off_axis_deg: 8.535327667191495
    tremor: 0.06744381334208437
  - kind: impulse
    direction: right
    magnitude: 4.688635984964965
    onset: 2.822732284989579
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.642732284989579
    duration: 1.481822685338487
    rise: 0.3793350466635056
    off_axis_deg: 18.80580025627693
    tremor: 0.008119603273157337
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-front
  object:
    shape: triangular_prism
    mass: 0.06476861075299516
    friction: 0.635527708701482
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
    magnitude: 4.09204071479204
    onset: 0.5
    duration: 1.602425880315463
    rise: 0.486081242794087
    off_axis_deg: 0.11455065010971488
    tremor: 0.02561753068482955
  - kind: pull
    direction: front
    magnitude: 2.755306851989422
    onset: 2.9024258803154632
    duration: 1.644554793892036
    rise: 0.231162803485998
    off_axis_deg: 17.486645340299624
    tremor: 0.057878717282479626
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.346980674207499
    duration: 2.0158468229351953
    rise: 0.6051882038283096
    off_axis_deg: 18.920564812046646
    tremor: 0.02331115734746392
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-up
  object:
    shape: triangular_prism
    mass: 0.09728497266935643
    friction: 0.9242301392837404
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
    magnitude: 4.320777678908643
    onset: 0.5
    duration: 2.015985162433317
    rise: 0.747559073047743
    off_axis_deg: 18.009925778676916
    tremor: 0.01140070295915291
  - kind: pull
    direction: up
    magnitude: 4.6770501416656645
    onset: 3.315985162433317
    duration: 1.9455822723475182
    rise: 0.5875771802512856
    off_axis_deg: 12.400123473771039
    tremor: 0.039808304383882984
  - kind: pull
    direction: back
    magnitude: 4.835762848962888
    onset: 6.061567434780835
    duration: 1.969364177472511
    rise: 0.4872662088724172
    off_axis_deg: 0.5662402525097443
    tremor: 0.07269448908228317
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-twist
  object:
    shape: triangular_prism
    mass: 0.07336661862883626
    friction: 0.6935707325083399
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
    magnitude: 2.964563782498881
    onset: 0.5
    duration: 2.064607156772359
    rise: 0.6681855781110675
    off_axis_deg: 12.749511614092386
    tremor: 0.06018223750780026
  - kind: torque
    axis: roll
    magnitude: 0.01617151317622628
    onset: 3.364607156772359
    duration: 1.35904411281256
    rise: 0.33397479373912564
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.497597678283869
    onset: 5.523651269584919
    duration: 1.7707154503166675
    rise: 0.5664996557693021
    off_axis_deg: 9.614795155334193
    tremor: 0.028864104682320778
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-bump
  object:
    shape: triangular_prism
    mass: 0.16918538907795624
    friction: 1.25376255612613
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
    magnitude: 3.9718612113298613
    onset: 0.5
    duration: 1.2328859142399078
    rise: 0.3474158892686145
    off_axis_deg: 13.687350514169571
    tremor: 0.05666846109562686
  - kind: impulse
    direction: down
    magnitude: 7.801357295289745
    onset: 2.532885914239908
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.430068944509206
    onset: 3.3528859142399083
    duration: 2.1004740111530773
    rise: 0.7589875686434047
    off_axis_deg: 10.685223366777969
    tremor: 0.025303383115837165
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-front
  object:
    shape: triangular_prism
    mass: 0.10575881123166928
    friction: 1.4355661880699104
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
    magnitude: 0.03518600638582457
    onset: 0.5
    duration: 1.6076371984181381
    rise: 0.5348349594133361
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.468292562628681
    onset: 2.907637198418138
    duration: 1.8686986453920105
    rise: 0.7277079878843027
    off_axis_deg: 0.3030866127382281
    tremor: 0.05235642363602895
  - kind: pull
    direction: back
    magnitude: 2.776576833193559
    onset: 5.576335843810148
    duration: 1.55754302509635
    rise: 0.45704064154265933
    off_axis_deg: 2.010927782515235
    tremor: 0.047897665749073746
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-up
  object:
    shape: triangular_prism
    mass: 0.29216242006595766
    friction: 1.4892951359343989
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
    magnitude: 0.022229220715269143
    onset: 0.5
    duration: 1.2071977507449394
    rise: 0.4880242679800695
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.1634047126432203
    onset: 2.5071977507449397
    duration: 1.2401206210361497
    rise: 0.31296123922847613
    off_axis_deg: 14.886495237705633
    tremor: 0.037499267092389016
  - kind: pull
    direction: back
    magnitude: 4.671766449347735
    onset: 4.547318371781089
    duration: 1.6796431372084406
    rise: 0.30265671271819455
    off_axis_deg: 1.2499540015503174
    tremor: 0.021070486548547426
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-down
  object:
    shape: triangular_prism
    mass: 0.09167712959962863
    friction: 0.9689531993119729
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
    magnitude: 0.028831295484653435
    onset: 0.5
    duration: 1.5029110672361496
    rise: 0.45849187252474966
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.5315930913379936
    onset: 2.80291106723615
    duration: 1.588279450351713
    rise: 0.47593958187197366
    off_axis_deg: 10.258354998036875
    tremor: 0.021573872580720545
  - kind: pull
    direction: back
    magnitude: 3.7230416207886905
    onset: 5.191190517587863
    duration: 1.8024218778099856
    rise: 0.38988649393483454
    off_axis_deg: 16.718872055685875
    tremor: 0.0257027130788026
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-bump
  object:
    shape: triangular_prism
    mass: 0.20492661156180425
    friction: 0.6323231770589435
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
    magnitude: 0.02546047426035883
    onset: 0.5
    duration: 1.0122227561969597
    rise: 0.3422385833415723
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: left
    magnitude: 8.423861695555832
    onset: 2.3122227561969595
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.13222275619696
    duration: 1.5795127587490805
    rise: 0.6386704189537877
    off_axis_deg: 4.034754829671428
    tremor: 0.05192227455608807
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-front
  object:
    shape: triangular_prism
    mass: 0.16950784653987666
    friction: 1.0109143761679529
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
    magnitude: 3.5479557934492774
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.208314059743426
    onset: 1.32
    duration: 1.4157005337346154
    rise: 0.5675420969644178
    off_axis_deg: 8.740760068286184
    tremor: 0.0028486962286940368
  - kind: pull
    direction: back
    magnitude: 4.554204256192559
    onset: 3.535700533734615
    duration: 1.5876935767218257
    rise: 0.5855663063163593
    off_axis_deg: 10.867903390625667
    tremor: 0.07715260652069059
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-up
  object:
    shape: triangular_prism
    mass: 0.19953737757227102
    friction: 1.3747498548503065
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
    magnitude: 9.814339255487312
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.511003263427581
    onset: 1.32
    duration: 1.7677115749651664
    rise: 0.7350308503604348
    off_axis_deg: 7.650803405984236
    tremor: 0.05695352348487391
  - kind: pull
    direction: back
    magnitude: 2.4910393672442557
    onset: 3.8877115749651665
    duration: 1.7030441482293068
    rise: 0.7158385108391203
    off_axis_deg: 4.488944351086374
    tremor: 0.046570715263490214
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-down
  object:
    shape: triangular_prism
    mass: 0.278343762658707
    friction: 1.256426794123629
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
    magnitude: 5.388478845133612
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.945219707384533
    onset: 1.32
    duration: 1.4286528693667138
    rise: 0.42040654056163584
    off_axis_deg: 2.8857718093787144
    tremor: 0.07271229447916595
  - kind: pull
    direction: back
    magnitude: 2.0080442242209546
    onset: 3.5486528693667134
    duration: 1.7869048292666752
    rise: 0.32982006595164354
    off_axis_deg: 3.411237260769413
    tremor: 0.07232827862247328
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-twist
  object:
    shape: triangular_prism
    mass: 0.09910409316044305
    friction: 1.2546518339993404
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
    magnitude: 6.974505801969396
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: pitch
    magnitude: 0.015558762820540833
    onset: 1.32
    duration: 1.4020110467811833
    rise: 0.3224839012975798
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.608968486876517
    onset: 3.5220110467811834
    duration: 1.7371075762203814
    rise: 0.3618697254254999
    off_axis_deg: 19.599879466827733
    tremor: 0.03280904160890086
  label: sequence
  faults: []
- name: sphere-back-0
  object:
    shape: sphere
    mass: 0.3995339105562822
    friction: 1.3014582305868627
  grasp_force: 1.8122616555214572
  sensor_noise: 1.826002185558611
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
    magnitude: 2.629398093640801
    onset: 0.5
    duration: 1.836787285810807
    rise: 0.43553607895507546
    off_axis_deg: 8.605138370861898
    tremor: 0.05974913119888612
  label: back
  faults: []
- name: sphere-back-1
  object:
    shape: sphere
    mass: 0.05549508994965895
    friction: 0.9985631282751667
  grasp_force: 2.0005607988360086
  sensor_noise: 0.7601200272350428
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
    magnitude: 3.736967156844589
    onset: 0.5
    duration: 1.4755844913710074
    rise: 0.4072786979842177
    off_axis_deg: 11.507740437994823
    tremor: 0.014524273900538249
  label: back
  faults: []
- name: sphere-back-2
  object:
    shape: sphere
    mass: 0.22706380140424293
    friction: 0.8218485376915354
  grasp_force: 2.173509087762468
  sensor_noise: 1.8844213513927004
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
    magnitude: 4.904753321682655
    onset: 0.5
    duration: 1.8837533968772857
    rise: 0.5927882014117233
    off_axis_deg: 17.074805232815514
    tremor: 0.060805257268635435
  label: back
  faults: []
- name: sphere-back-3
  object:
    shape: sphere
    mass: 0.33300772677161977
    friction: 0.666452587448277
  grasp_force: 2.1373267104201874
  sensor_noise: 1.1982203956047277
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
    magnitude: 3.872155020940831
    onset: 0.5
    duration: 1.6237630579948439
    rise: 0.7572285966199879
    off_axis_deg: 9.002111231951602
    tremor: 0.055156170575426836
  label: back
  faults: []
- name: sphere-back-4
  object:
    shape: sphere
    mass: 0.29729116476624085
    friction: 0.5024899686335916
  grasp_force: 1.9734578373653822
  sensor_noise: 0.8195347001614737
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
    magnitude: 2.3108590344622186
    onset: 0.5
    duration: 1.8142182091899017
    rise: 0.6380500340883859
    off_axis_deg: 11.283204003074603
    tremor: 0.02355177341795045
  label: back
  faults: []
- name: sphere-back-5
  object:
    shape: sphere
    mass: 0.10205317134189826
    friction: 0.6216991737976699
  grasp_force: 2.2824953789002516
  sensor_noise: 1.53646733000156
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
    magnitude: 2.232705486073802
    onset: 0.5
    duration: 1.6083290838013455
    rise: 0.6414760882566913
    off_axis_deg: 6.825182628497394
    tremor: 0.03574636524953025
  label: back
  faults: []
- name: sphere-back-6
  object:
    shape: sphere
    mass: 0.0729170765024877
    friction: 0.5136907874196202
  grasp_force: 1.8026831096048854
  sensor_noise: 0.6652432649157805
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
    magnitude: 4.109396596787716
    onset: 0.5
    duration: 1.4563480140496503
    rise: 0.6252362153758263
    off_axis_deg: 8.12893273042979
    tremor: 0.030208489523305727
  label: back
  faults: []
- name: sphere-back-7
  object:
    shape: sphere
    mass: 0.14136226046326555
    friction: 0.8691411428708802
  grasp_force: 2.1324901411804906
  sensor_noise: 1.730977726746875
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
    magnitude: 1.0334740126916468
    onset: 0.5
    duration: 1.7752247789758744
    rise: 0.5678072542435146
    off_axis_deg: 19.296291558400707
    tremor: 0.06274635335504783
  label: back
  faults: []
- name: sphere-back-8
  object:
    shape: sphere
    mass: 0.11462278831302646
    friction: 1.0464797313948262
  grasp_force: 1.9263458422429633
  sensor_noise: 1.6720716976214298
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
    magnitude: 2.8789119158002228
    onset: 0.5
    duration: 1.84199776755032
    rise: 0.46887173103359614
    off_axis_deg: 15.637313447618332
    tremor: 0.0715039002731311
  label: back
  faults: []
- name: sphere-back-9
  object:
    shape: sphere
    mass: 0.1493156749968197
    friction: 0.9870236361037174
  grasp_force: 2.265906820909856
  sensor_noise: 1.5358669742149698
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
    magnitude: 3.94605263788516
    onset: 0.5
    duration: 1.3315535672050571
    rise: 0.37404925391547206
    off_axis_deg: 1.1571479675134433
    tremor: 0.0022079677200107107
  label: back
  faults: []
- name: sphere-back-10
  object:
    shape: sphere
    mass: 0.19718728333569302
    friction: 0.7383859578462793
  grasp_force: 1.7676802595971577
  sensor_noise: 1.1101241913751503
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
    magnitude: 2.3310830281194788
    onset: 0.5
    duration: 1.360085795079866
    rise: 0.24525605860865674
    off_axis_deg: 0.5972690809694514
    tremor: 0.0601409338416708
  label: back
  faults: []
- name: sphere-back-11
  object:
    shape: sphere
    mass: 0.47230331229530687
    friction: 1.0697962755334198
  grasp_force: 2.1345043894051092
  sensor_noise: 1.092005605969235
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
    magnitude: 2.357264276025468
    onset: 0.5
    duration: 1.984693198665338
    rise: 0.7005953620367598
    off_axis_deg: 12.90272061747834
    tremor: 0.07157849731600467
  label: back
  faults: []
- name: sphere-back-12
  object:
    shape: sphere
    mass: 0.22696438038016475
    friction: 0.6719110559599378
  grasp_force: 2.049047820839039
  sensor_noise: 1.5283930558734093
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
    magnitude: 3.675496140977786
    onset: 0.5
    duration: 1.3954781507694054
    rise: 0.5356474076287241
    off_axis_deg: 15.450452324850213
    tremor: 0.009265439088639367
  label: back
  faults: []
- name: sphere-back-13
  object:
    shape: sphere
    mass: 0.21124561100987038
    friction: 0.9075113887645202
  grasp_force: 2.1268195125826033
  sensor_noise: 1.3676989692759758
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
    magnitude: 2.702611215749269
    onset: 0.5
    duration: 1.7442242052545054
    rise: 0.4495214416545804
    off_axis_deg: 7.803030775985141
    tremor: 0.04781471800723497
  label: back
  faults: []
- name: sphere-back-14
  object:
    shape: sphere
    mass: 0.33959681947800896
    friction: 1.298168154867894
  grasp_force: 2.1950250188388605
  sensor_noise: 1.0156981159495844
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
    magnitude: 1.135315538214285
    onset: 0.5
    duration: 1.282245989565007
    rise: 0.4600635295310517
    off_axis_deg: 3.397836747137344
    tremor: 0.0032740890486327337
  label: back
  faults: []
- name: sphere-back-15
  object:
    shape: sphere
    mass: 0.1285801909192788
    friction: 0.637920939187303
  grasp_force: 1.7549084060149258
  sensor_noise: 0.909291976909296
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
    magnitude: 3.8257774975054875
    onset: 0.5
    duration: 2.0176689024714642
    rise: 0.6544344605072421
    off_axis_deg: 7.99150715934362
    tremor: 0.0756637568684901
  label: back
  faults: []
- name: sphere-back-16
  object:
    shape: sphere
    mass: 0.19172532431535894
    friction: 0.7077054489743513
  grasp_force: 2.024148465282252
  sensor_noise: 1.1151372086973115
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
    magnitude: 4.427546864608479
    onset: 0.5
    duration: 2.089408357899334
    rise: 0.6617988218015305
    off_axis_deg: 9.290545058022497
    tremor: 0.05715693362017137
  label: back
  faults: []
- name: sphere-back-17
  object:
    shape: sphere
    mass: 0.4499930829530574
    friction: 0.7562363298959808
  grasp_force: 1.9503606259955288
  sensor_noise: 0.8725418335073518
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
    magnitude: 2.1002787245175214
    onset: 0.5
    duration: 1.6597490218616517
    rise: 0.47404206272011934
    off_axis_deg: 19.907048502146036
    tremor: 0.07469428842626902
  label: back
  faults: []
- name: sphere-back-18
  object:
    shape: sphere
    mass: 0.05766460981106385
    friction: 1.1825542129821973
  grasp_force: 1.8090565108339614
  sensor_noise: 0.5856900758466504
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
    magnitude: 2.362991284970735
    onset: 0.5
    duration: 1.5770006630614244
    rise: 0.44846812879032016
    off_axis_deg: 16.33341371478252
    tremor: 0.0397603248939824
  label: back
  faults: []
- name: sphere-back-19
  object:
    shape: sphere
    mass: 0.3487552399342205
    friction: 1.1476485672255727
  grasp_force: 1.8068315456705413
  sensor_noise: 0.7960649808311746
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
    magnitude: 4.123014169499851
    onset: 0.5
    duration: 1.1476537537235039
    rise: 0.32356059290368583
    off_axis_deg: 10.394021966496611
    tremor: 0.013958031806860465
  label: back
  faults: []
- name: sphere-back-20
  object:
    shape: sphere
    mass: 0.39389044029245934
    friction: 0.9205892964549377
  grasp_force: 2.089915964384969
  sensor_noise: 1.6238625186309479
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
    magnitude: 1.4915829705715047
    onset: 0.5
    duration: 1.4251507233550802
    rise: 0.5124726577342351
    off_axis_deg: 14.67463244793361
    tremor: 0.001290825767304078
  label: back
  faults: []
- name: sphere-back-21
  object:
    shape: sphere
    mass: 0.3807271907612458
    friction: 0.5955587616605146
  grasp_force: 2.0417378497914247
  sensor_noise: 0.6505228484509586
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
    magnitude: 2.209313484547683
    onset: 0.5
    duration: 2.0337236598323867
    rise: 0.6627428614956961
    off_axis_deg: 3.569967970693575
    tremor: 0.02176289158690137
  label: back
  faults: []
- name: sphere-back-22
  object:
    shape: sphere
    mass: 0.36084286740429994
    friction: 1.2562891860411172
  grasp_force: 1.8833794960326233
  sensor_noise: 0.6877648708843618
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
    magnitude: 3.058378439326156
    onset: 0.5
    duration: 1.231465131169018
    rise: 0.3846522302577044
    off_axis_deg: 9.13726340549141
    tremor: 0.00811670015179974
  label: back
  faults: []
- name: sphere-back-23
  object:
    shape: sphere
    mass: 0.12136152487007389
    friction: 1.0955946340654936
  grasp_force: 1.937080181741434
  sensor_noise: 0.6053463933813579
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
    magnitude: 4.671339704130325
    onset: 0.5
    duration: 1.4292663000469847
    rise: 0.5198653174577004
    off_axis_deg: 2.7602714712052245
    tremor: 0.00780821005239603
  label: back
  faults: []
- name: sphere-front-0
  object:
    shape: sphere
    mass: 0.254452758532469
    friction: 1.0035297686152238
  grasp_force: 2.032214834329192
  sensor_noise: 0.5717465596465914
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
    magnitude: 2.470301239171904
    onset: 0.5
    duration: 1.6503520333548196
    rise: 0.449802500967873
    off_axis_deg: 0.7807537750762861
    tremor: 0.016242802731294727
  label: front
  faults: []
- name: sphere-front-1
  object:
    shape: sphere
    mass: 0.49864971295496097
    friction: 0.9735737464565866
  grasp_force: 1.8306093348916148
  sensor_noise: 0.5473011488940436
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
    magnitude: 1.0428228804098922
    onset: 0.5
    duration: 1.7812205900774616
    rise: 0.5549265641060648
    off_axis_deg: 3.9979635541326464
    tremor: 0.008452456178153475
  label: front
  faults: []
- name: sphere-front-2
  object:
    shape: sphere
    mass: 0.48698698477524016
    friction: 1.0700383846819685
  grasp_force: 1.7386206507328377
  sensor_noise: 1.6687798128906997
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
    magnitude: 2.172135236063187
    onset: 0.5
    duration: 1.158572810725777
    rise: 0.30689836066457105
    off_axis_deg: 0.032573186897557616
    tremor: 0.06077628226544407
  label: front
  faults: []
- name: sphere-front-3
  object:
    shape: sphere
    mass: 0.1143193665336991
    friction: 1.1025853467453652
  grasp_force: 2.159498556215583
  sensor_noise: 1.8157632220393831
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
    magnitude: 1.7179819268868952
    onset: 0.5
    duration: 1.7627681651041252
    rise: 0.42525884337787634
    off_axis_deg: 3.7887589900004515
    tremor: 0.07193732971345601
  label: front
  faults: []
- name: sphere-front-4
  object:
    shape: sphere
    mass: 0.4396789015963703
    friction: 1.2182385441876769
  grasp_force: 1.7165530914951603
  sensor_noise: 1.836683075793898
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
    magnitude: 2.482196425343972
    onset: 0.5
    duration: 1.4724717925488635
    rise: 0.4106283193783581
    off_axis_deg: 15.141446448386018
    tremor: 0.06713348517787879
  label: front
  faults: []
- name: sphere-front-5
  object:
    shape: sphere
    mass: 0.30815368654582564
    friction: 1.262589003818027
  grasp_force: 1.7561662532923876
  sensor_noise: 0.9836015630631512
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
    magnitude: 1.5963643050299758
    onset: 0.5
    duration: 1.3604588794234167
    rise: 0.3432877318651676
    off_axis_deg: 13.863551612402468
    tremor: 0.041773077832257054
  label: front
  faults: []
- name: sphere-front-6
  object:
    shape: sphere
    mass: 0.22304385876039445
    friction: 1.324253331841315
  grasp_force: 1.7084917903994536
  sensor_noise: 1.4812655590466748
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
    magnitude: 1.7110644845529621
    onset: 0.5
    duration: 1.106170928164186
    rise: 0.2659389149683914
    off_axis_deg: 13.327310593966635
    tremor: 0.06614859895081215
  label: front
  faults: []
- name: sphere-front-7
  object:
    shape: sphere
    mass: 0.338149117478001
    friction: 1.3849451238632975
  grasp_force: 1.7007046886323571
  sensor_noise: 1.7356783895589012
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
    magnitude: 3.7353961016677855
    onset: 0.5
    duration: 1.4864707122535612
    rise: 0.5069473866064484
    off_axis_deg: 4.91754642236563
    tremor: 0.013504639531152787
  label: front
  faults: []
- name: sphere-front-8
  object:
    shape: sphere
    mass: 0.3442026857155587
    friction: 0.7037294717614634
  grasp_force: 2.2351053352099175
  sensor_noise: 0.5509236593589393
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
    magnitude: 1.7500178955918142
    onset: 0.5
    duration: 1.2617606337393867
    rise: 0.2566033461899195
    off_axis_deg: 10.815151767599351
    tremor: 0.06323702227732383
  label: front
  faults: []
- name: sphere-front-9
  object:
    shape: sphere
    mass: 0.0504969939210071
    friction: 0.5827215628601912
  grasp_force: 1.9884379141694264
  sensor_noise: 1.5482326485848066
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
    magnitude: 1.3861596709132007
    onset: 0.5
    duration: 1.3471537639266067
    rise: 0.45787285082392826
    off_axis_deg: 16.1058337698657
    tremor: 0.016056247755702264
  label: front
  faults: []
- name: sphere-front-10
  object:
    shape: sphere
    mass: 0.3383971635116684
    friction: 1.1164592872169536
  grasp_force: 2.169313757923155
  sensor_noise: 1.0982687999608323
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
    magnitude: 3.4846772712142395
    onset: 0.5
    duration: 1.7266828899575433
    rise: 0.5094276026175621
    off_axis_deg: 4.133167615483093
    tremor: 0.015283897699423746
  label: front
  faults: []
- name: sphere-front-11
  object:
    shape: sphere
    mass: 0.23908280101854484
    friction: 1.3710997590595784
  grasp_force: 2.179323317478069
  sensor_noise: 0.781735085230648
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
    magnitude: 1.138017877001344
    onset: 0.5
    duration: 1.3835382493169635
    rise: 0.31677074836528996
    off_axis_deg: 8.914453328643887
    tremor: 0.004919145884920564
  label: front
  faults: []
- name: sphere-front-12
  object:
    shape: sphere
    mass: 0.22383243028993594
    friction: 0.6601181763565789
  grasp_force: 1.7286597282874752
  sensor_noise: 1.1836363016920493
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
    magnitude: 4.059507806292096
    onset: 0.5
    duration: 1.4654947520722623
    rise: 0.6228846434365207
    off_axis_deg: 1.629126932091236
    tremor: 0.0164893436105842
  label: front
  faults: []
- name: sphere-front-13
  object:
    shape: sphere
    mass: 0.2469398046489646
    friction: 1.1388069364198878
  grasp_force: 1.731050114659192
  sensor_noise: 1.0350140336958387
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
    magnitude: 4.0263514246632965
    onset: 0.5
    duration: 1.7436202706073423
    rise: 0.2600394632653806
    off_axis_deg: 2.3485330600449306
    tremor: 0.027239012116141596
  label: front
  faults: []
- name: sphere-front-14
  object:
    shape: sphere
    mass: 0.33799187880355575
    friction: 1.3971614256906513
  grasp_force: 1.8755130613283244
  sensor_noise: 1.7875186268115213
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
    magnitude: 2.4947524772037704
    onset: 0.5
    duration: 1.537198939980926
    rise: 0.3982470226749752
    off_axis_deg: 18.106187800603475
    tremor: 0.004787031387920644
  label: front
  faults: []
- name: sphere-front-15
  object:
    shape: sphere
    mass: 0.07015717353423409
    friction: 0.7345649361873131
  grasp_force: 1.7560540247102963
  sensor_noise: 1.2045933588091455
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
    magnitude: 3.122964332688932
    onset: 0.5
    duration: 2.0990494408393845
    rise: 0.6585657054838653
    off_axis_deg: 17.938006662989558
    tremor: 0.062096471703482856
  label: front
  faults: []
- name: sphere-front-16
  object:
    shape: sphere
    mass: 0.3579179908336771
    friction: 0.5444081012091171
  grasp_force: 1.735143107310543
  sensor_noise: 0.6212593857346862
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
    magnitude: 3.4186325588573596
    onset: 0.5
    duration: 1.664936740648192
    rise: 0.25121800428869623
    off_axis_deg: 11.653117769839799
    tremor: 0.020997056685192427
  label: front
  faults: []
- name: sphere-front-17
  object:
    shape: sphere
    mass: 0.3514090633002668
    friction: 1.013646413861152
  grasp_force: 2.2161375099213685
  sensor_noise: 1.8033719984939682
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
    magnitude: 4.691300226574903
    onset: 0.5
    duration: 2.0478499043082916
    rise: 0.7723613849493745
    off_axis_deg: 9.83270690428698
    tremor: 0.0015384482935656685
  label: front
  faults: []
- name: sphere-front-18
  object:
    shape: sphere
    mass: 0.38232363355977944
    friction: 1.255801628565559
  grasp_force: 1.8112207729722638
  sensor_noise: 1.5743254180286759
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
    magnitude: 3.979960050300198
    onset: 0.5
    duration: 1.9062605715714334
    rise: 0.5825611890597723
    off_axis_deg: 16.26945448769163
    tremor: 0.005286267408239924
  label: front
  faults: []
- name: sphere-front-19
  object:
    shape: sphere
    mass: 0.46861041051237157
    friction: 1.4068127989783163
  grasp_force: 1.8763342014374615
  sensor_noise: 0.6256627318383376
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
    magnitude: 4.699397907065594
    onset: 0.5
    duration: 1.0825540433701208
    rise: 0.21961336027047465
    off_axis_deg: 15.182872303853319
    tremor: 0.01968727062691482
  label: front
  faults: []
- name: sphere-front-20
  object:
    shape: sphere
    mass: 0.3363653534501974
    friction: 1.1367279594904598
  grasp_force: 1.9668625436167124
  sensor_noise: 0.8705100165169422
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
    magnitude: 3.6540699253132374
    onset: 0.5
    duration: 2.198833297316356
    rise: 0.7942701352041077
    off_axis_deg: 9.074153907740927
    tremor: 0.0637157260906731
  label: front
  faults: []
- name: sphere-front-21
  object:
    shape: sphere
    mass: 0.31379177658303564
    friction: 0.8676582492818862
  grasp_force: 2.1009544309418073
  sensor_noise: 1.8787093714416905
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
    magnitude: 1.5814869463896257
    onset: 0.5
    duration: 1.373921282731573
    rise: 0.20965873482712674
    off_axis_deg: 15.349960124788563
    tremor: 0.013627503528094938
  label: front
  faults: []
- name: sphere-front-22
  object:
    shape: sphere
    mass: 0.39210102586086953
    friction: 1.3769049775489028
  grasp_force: 1.8788583231915454
  sensor_noise: 1.7034280456123074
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
    magnitude: 1.1448475528805258
    onset: 0.5
    duration: 1.793056874672212
    rise: 0.38425417047290444
    off_axis_deg: 11.560327909204545
    tremor: 0.07257113328158797
  label: front
  faults: []
- name: sphere-front-23
  object:
    shape: sphere
    mass: 0.12873057121981396
    friction: 0.9885300417299239
  grasp_force: 1.9117030831956643
  sensor_noise: 1.6415765549441361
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
    magnitude: 2.5952848685802827
    onset: 0.5
    duration: 1.4656509700509748
    rise: 0.39537093654209443
    off_axis_deg: 0.9423993305398182
    tremor: 0.0037612267046242386
  label: front
  faults: []
- name: sphere-up-0
  object:
    shape: sphere
    mass: 0.15874647594694885
    friction: 0.7654532448535378
  grasp_force: 2.2255908547712138
  sensor_noise: 1.1366999680394598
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
    magnitude: 2.9820228227870014
    onset: 0.5
    duration: 2.0716606869491248
    rise: 0.6825205361432002
    off_axis_deg: 4.609674912978063
    tremor: 0.028597387205065584
  label: up
  faults: []
- name: sphere-up-1
  object:
    shape: sphere
    mass: 0.4193263330687394
    friction: 0.8373068630327396
  grasp_force: 1.930913601103586
  sensor_noise: 0.9082657752414374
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
    magnitude: 4.899630786779797
    onset: 0.5
    duration: 2.0216004633704103
    rise: 0.7996618240514
    off_axis_deg: 13.540733456762315
    tremor: 0.04012495735966674
  label: up
  faults: []
- name: sphere-up-2
  object:
    shape: sphere
    mass: 0.17011865074472302
    friction: 1.1944468735388065
  grasp_force: 1.999246736110964
  sensor_noise: 1.3039217650887154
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
    magnitude: 3.708179645002877
    onset: 0.5
    duration: 1.8916929173518449
    rise: 0.4642221534822413
    off_axis_deg: 6.078557775370667
    tremor: 0.05988402121131361
  label: up
  faults: []
- name: sphere-up-3
  object:
    shape: sphere
    mass: 0.29639172637093275
    friction: 1.0096590030015495
  grasp_force: 2.1727843990887368
  sensor_noise: 0.7093180759103694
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
    magnitude: 3.8014263990107495
    onset: 0.5
    duration: 1.609101563302954
    rise: 0.5134694428960347
    off_axis_deg: 13.644836347254547
    tremor: 0.04305034200576026
  label: up
  faults: []
- name: sphere-up-4
  object:
    shape: sphere
    mass: 0.2768644882400545
    friction: 0.6057706354869576
  grasp_force: 2.1171798971188935
  sensor_noise: 1.8498161970831526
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
    magnitude: 4.309829336710136
    onset: 0.5
    duration: 2.041144722912752
    rise: 0.6660103574260288
    off_axis_deg: 11.151947617962684
    tremor: 0.014025079188698806
  label: up
  faults: []
- name: sphere-up-5
  object:
    shape: sphere
    mass: 0.37166123618204133
    friction: 1.2561109309287901
  grasp_force: 1.9763203835326317
  sensor_noise: 1.0471270308863758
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
    magnitude: 1.2180357008373428
    onset: 0.5
    duration: 1.813954532378233
    rise: 0.40413903995604733
    off_axis_deg: 16.62579462010774
    tremor: 0.051636350285957866
  label: up
  faults: []
- name: sphere-up-6
  object:
    shape: sphere
    mass: 0.06481612693969704
    friction: 0.7175194343905025
  grasp_force: 2.1559148266348016
  sensor_noise: 1.4552033087517724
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
    magnitude: 4.329361097987294
    onset: 0.5
    duration: 1.428205490521273
    rise: 0.4823719662724126
    off_axis_deg: 15.835884347454849
    tremor: 0.04909030481124141
  label: up
  faults: []
- name: sphere-up-7
  object:
    shape: sphere
    mass: 0.300106025269665
    friction: 0.6102567216956649
  grasp_force: 2.2777891124784873
  sensor_noise: 0.738214034491973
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
    magnitude: 4.068829191252425
    onset: 0.5
    duration: 1.64746825381094
    rise: 0.7435432982482895
    off_axis_deg: 1.6440060638234555
    tremor: 0.05232117469130543
  label: up
  faults: []
- name: sphere-up-8
  object:
    shape: sphere
    mass: 0.44280339861573426
    friction: 1.3146968148387772
  grasp_force: 1.9686537834137088
  sensor_noise: 0.5597567325670727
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
    magnitude: 3.1370061564818053
    onset: 0.5
    duration: 1.5886479041913546
    rise: 0.6559233999864243
    off_axis_deg: 4.234495798811244
    tremor: 0.07512560693722341
  label: up
  faults: []
- name: sphere-up-9
  object:
    shape: sphere
    mass: 0.06550798058395746
    friction: 1.3552250449762144
  grasp_force: 1.7500982032933905
  sensor_noise: 0.6983769337743896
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
    magnitude: 1.1159728671376565
    onset: 0.5
    duration: 1.09276303072949
    rise: 0.2877953386857511
    off_axis_deg: 2.3343308966464593
    tremor: 0.07030257268037379
  label: up
  faults: []
- name: sphere-up-10
  object:
    shape: sphere
    mass: 0.2181315026474861
    friction: 0.8169613423558173
  grasp_force: 2.1123977473671833
  sensor_noise: 1.017710892737403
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
    magnitude: 2.953189162106972
    onset: 0.5
    duration: 1.59353563855254
    rise: 0.27362390984785306
    off_axis_deg: 12.888978905097282
    tremor: 0.05251913836168907
  label: up
  faults: []
- name: sphere-up-11
  object:
    shape: sphere
    mass: 0.23895477445847751
    friction: 1.0322516022951795
  grasp_force: 1.7717117507960767
  sensor_noise: 0.6507531709106684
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
    magnitude: 1.9058804161722005
    onset: 0.5
    duration: 1.7858061751855097
    rise: 0.6206166144661338
    off_axis_deg: 9.652836900250591
    tremor: 0.06296058746618806
  label: up
  faults: []
- name: sphere-up-12
  object:
    shape: sphere
    mass: 0.4663486126834163
    friction: 0.6646960076063415
  grasp_force: 2.172833098288976
  sensor_noise: 1.8730239783737082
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
    magnitude: 3.987855054047941
    onset: 0.5
    duration: 1.4071057415116341
    rise: 0.3443610048305916
    off_axis_deg: 8.71384250594601
    tremor: 0.06517506887080882
  label: up
  faults: []
- name: sphere-up-13
  object:
    shape: sphere
    mass: 0.3149725535142177
    friction: 0.5706055290772304
  grasp_force: 2.1281059313576582
  sensor_noise: 0.7870634820415279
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
    magnitude: 1.8864652589233333
    onset: 0.5
    duration: 1.8250601328476765
    rise: 0.47369386469011304
    off_axis_deg: 3.435334355517927
    tremor: 0.01691781125267825
  label: up
  faults: []
- name: sphere-up-14
  object:
    shape: sphere
    mass: 0.3322723300577772
    friction: 0.6963521758176766
  grasp_force: 1.9676281394945117
  sensor_noise: 1.7909003178143008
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
    magnitude: 3.4401756979371214
    onset: 0.5
    duration: 1.9242223720074978
    rise: 0.7989553799851983
    off_axis_deg: 17.29167940597024
    tremor: 0.05638655962535797
  label: up
  faults: []
- name: sphere-up-15
  object:
    shape: sphere
    mass: 0.42526791115509427
    friction: 0.8929882619283782
  grasp_force: 1.895832401632482
  sensor_noise: 0.9503632839888845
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
    magnitude: 3.713551887490287
    onset: 0.5
    duration: 1.5317101925965324
    rise: 0.5576156958116115
    off_axis_deg: 18.6701094004354
    tremor: 0.07586149568283376
  label: up
  faults: []
- name: sphere-up-16
  object:
    shape: sphere
    mass: 0.07841105380185895
    friction: 1.4950678515835156
  grasp_force: 2.291073915307829
  sensor_noise: 1.5718520973322656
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
    magnitude: 4.859566003064883
    onset: 0.5
    duration: 1.67097717192509
    rise: 0.6288451297276567
    off_axis_deg: 8.906123140309095
    tremor: 0.0414695136933648
  label: up
  faults: []
- name: sphere-up-17
  object:
    shape: sphere
    mass: 0.18932521797676255
    friction: 0.9793755674272596
  grasp_force: 1.8636365620122968
  sensor_noise: 0.8042524162218267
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
    magnitude: 4.728090484106726
    onset: 0.5
    duration: 1.9712615984679769
    rise: 0.6946943480802454
    off_axis_deg: 6.99391666803262
    tremor: 0.006074768495060479
  label: up
  faults: []
- name: sphere-up-18
  object:
    shape: sphere
    mass: 0.232584559764773
    friction: 0.6600603953014235
  grasp_force: 1.9852428374790985
  sensor_noise: 0.8552506313336674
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
    magnitude: 1.222399252049228
    onset: 0.5
    duration: 1.1796299954560951
    rise: 0.34001742184402306
    off_axis_deg: 3.5124665097137275
    tremor: 0.0678374080215419
  label: up
  faults: []
- name: sphere-up-19
  object:
    shape: sphere
    mass: 0.4471261916488954
    friction: 1.340257923494186
  grasp_force: 1.963552817513005
  sensor_noise: 0.8192551715141356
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
    magnitude: 3.349804715605641
    onset: 0.5
    duration: 2.089212848293543
    rise: 0.7059418461037266
    off_axis_deg: 5.05228253201027
    tremor: 0.0012482660146133728
  label: up
  faults: []
- name: sphere-up-20
  object:
    shape: sphere
    mass: 0.08061279716390495
    friction: 1.2835666258043597
  grasp_force: 2.1953587732185924
  sensor_noise: 1.169951912440057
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
    magnitude: 3.985928709468688
    onset: 0.5
    duration: 1.6258015234709096
    rise: 0.5020588853181298
    off_axis_deg: 0.4243187034651208
    tremor: 0.0582917662613234
  label: up
  faults: []
- name: sphere-up-21
  object:
    shape: sphere
    mass: 0.11246649089229546
    friction: 0.8157245612448341
  grasp_force: 1.9632379349275004
  sensor_noise: 1.4261193084227863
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
    magnitude: 1.0477123549769094
    onset: 0.5
    duration: 1.353366614178467
    rise: 0.20789895710862527
    off_axis_deg: 4.113576166534683
    tremor: 0.022156846527056732
  label: up
  faults: []
- name: sphere-up-22
  object:
    shape: sphere
    mass: 0.08040454340645378
    friction: 0.5816986824887419
  grasp_force: 2.14487666038428
  sensor_noise: 1.3188313168570351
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
    magnitude: 1.4835890514997514
    onset: 0.5
    duration: 1.486664129565646
    rise: 0.2792216537573671
    off_axis_deg: 7.5289758186798705
    tremor: 0.022071324727722833
  label: up
  faults: []
- name: sphere-up-23
  object:
    shape: sphere
    mass: 0.2505833242591355
    friction: 1.1791171104207157
  grasp_force: 2.0608466504441063
  sensor_noise: 0.7599192800823666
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
    magnitude: 4.784205252246355
    onset: 0.5
    duration: 1.3472100684910613
    rise: 0.4061873222484008
    off_axis_deg: 14.222747275577174
    tremor: 0.059439887464957146
  label: up
  faults: []
- name: sphere-down-0
  object:
    shape: sphere
    mass: 0.2770486884167473
    friction: 0.9885199309771068
  grasp_force: 1.8266568529889131
  sensor_noise: 1.0987020166107064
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
    magnitude: 3.094896879815839
    onset: 0.5
    duration: 1.9948401156925228
    rise: 0.7325303306330984
    off_axis_deg: 7.52251182946708
    tremor: 0.028154882325924602
  label: down
  faults: []
- name: sphere-down-1
  object:
    shape: sphere
    mass: 0.40552347047438003
    friction: 0.8128292710592926
  grasp_force: 1.9866613083465134
  sensor_noise: 1.2339127963043277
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
    magnitude: 4.137728362929071
    onset: 0.5
    duration: 1.7545102566360495
    rise: 0.25828603970091546
    off_axis_deg: 10.856359906643274
    tremor: 0.004707395026240091
  label: down
  faults: []
- name: sphere-down-2
  object:
    shape: sphere
    mass: 0.3144024120950232
    friction: 1.353100886694578
  grasp_force: 1.8901806202776523
  sensor_noise: 1.894939124413943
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
    magnitude: 4.48813509023169
    onset: 0.5
    duration: 1.7368032915232452
    rise: 0.2555118312796908
    off_axis_deg: 10.529393553997242
    tremor: 0.04158124182195652
  label: down
  faults: []
- name: sphere-down-3
  object:
    shape: sphere
    mass: 0.4728642766611145
    friction: 1.3919163088736313
  grasp_force: 1.899434028424921
  sensor_noise: 1.3768102796943018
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
    magnitude: 3.4841235127365056
    onset: 0.5
    duration: 1.2441820962176835
    rise: 0.2138784000461682
    off_axis_deg: 10.919306273239224
    tremor: 0.07267135139906251
  label: down
  faults: []
- name: sphere-down-4
  object:
    shape: sphere
    mass: 0.3498536339941199
    friction: 0.9262343539036497
  grasp_force: 2.2919072472313498
  sensor_noise: 0.8289651962424247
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
    magnitude: 4.721623304168476
    onset: 0.5
    duration: 1.3679016013068712
    rise: 0.5174214018111798
    off_axis_deg: 18.436466083983063
    tremor: 0.009795383938288191
  label: down
  faults: []
- name: sphere-down-5
  object:
    shape: sphere
    mass: 0.2483231403809973
    friction: 0.6978004992794966
  grasp_force: 2.170395996805215
  sensor_noise: 1.5832642089421496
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
    magnitude: 2.6804411600420415
    onset: 0.5
    duration: 1.6612521635080504
    rise: 0.21187297010756254
    off_axis_deg: 7.064043322042699
    tremor: 0.02358260551457536
  label: down
  faults: []
- name: sphere-down-6
  object:
    shape: sphere
    mass: 0.26168107444651745
    friction: 1.135435731947524
  grasp_force: 1.8740660396684055
  sensor_noise: 1.3714972548761688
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
    magnitude: 2.2057539838421256
    onset: 0.5
    duration: 1.2654029597805523
    rise: 0.3584842238168464
    off_axis_deg: 2.163230338956623
    tremor: 0.061425335405358224
  label: down
  faults: []
- name: sphere-down-7
  object:
    shape: sphere
    mass: 0.07049657003684222
    friction: 1.3362495799724528
  grasp_force: 1.9434987136502961
  sensor_noise: 1.8661872097455863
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
    magnitude: 3.0684056154254478
    onset: 0.5
    duration: 1.5401910929955482
    rise: 0.4568793800592851
    off_axis_deg: 8.598667468838483
    tremor: 0.062083810725466496
  label: down
  faults: []
- name: sphere-down-8
  object:
    shape: sphere
    mass: 0.4206371886845709
    friction: 0.6986933865563751
  grasp_force: 1.919757526881596
  sensor_noise: 1.4389710020743178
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
    magnitude: 2.4253295638716432
    onset: 0.5
    duration: 1.708770043158176
    rise: 0.47081629720087376
    off_axis_deg: 0.0760783127727116
    tremor: 0.031402400852501774
  label: down
  faults: []
- name: sphere-down-9
  object:
    shape: sphere
    mass: 0.18383289525272217
    friction: 1.2244422157021653
  grasp_force: 1.8810131371839962
  sensor_noise: 1.0622070759337563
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
    magnitude: 3.635521252604986
    onset: 0.5
    duration: 1.9697343920860453
    rise: 0.6789839501179139
    off_axis_deg: 1.0182162755342272
    tremor: 0.05487561777318566
  label: down
  faults: []
- name: sphere-down-10
  object:
    shape: sphere
    mass: 0.3121057532278362
    friction: 1.0273466718208875
  grasp_force: 2.0501711369133817
  sensor_noise: 0.8027390383819419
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
    magnitude: 2.976661138340685
    onset: 0.5
    duration: 1.130636063324543
    rise: 0.26741181267703407
    off_axis_deg: 10.95833799758967
    tremor: 0.07355244839600063
  label: down
  faults: []
- name: sphere-down-11
  object:
    shape: sphere
    mass: 0.25392431848431546
    friction: 0.720638150428581
  grasp_force: 2.151890549900802
  sensor_noise: 1.7838670430914878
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
    magnitude: 1.4880416969819463
    onset: 0.5
    duration: 1.973393640883649
    rise: 0.5319020728627433
    off_axis_deg: 0.4468452028890524
    tremor: 0.021864785454260512
  label: down
  faults: []
- name: sphere-down-12
  object:
    shape: sphere
    mass: 0.3675412936331823
    friction: 1.4459994111748253
  grasp_force: 2.204590044269456
  sensor_noise: 1.0149793421597035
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
    magnitude: 1.7897991098525368
    onset: 0.5
    duration: 1.7854407771054763
    rise: 0.6027166254382714
    off_axis_deg: 11.691557595170393
    tremor: 0.06722356610671625
  label: down
  faults: []
- name: sphere-down-13
  object:
    shape: sphere
    mass: 0.284315090837177
    friction: 0.9229716762047399
  grasp_force: 1.8086663031660617
  sensor_noise: 0.8186357202040591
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
    magnitude: 2.448364501500812
    onset: 0.5
    duration: 1.6866172265690311
    rise: 0.5919084556569819
    off_axis_deg: 12.460011711102448
    tremor: 0.0144727628263108
  label: down
  faults: []
- name: sphere-down-14
  object:
    shape: sphere
    mass: 0.0833126606624772
    friction: 1.2579129200737726
  grasp_force: 1.9318784130919973
  sensor_noise: 0.5931643962342552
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
    magnitude: 1.8747718567608773
    onset: 0.5
    duration: 2.060619877763296
    rise: 0.6935878301516374
    off_axis_deg: 3.942747191209688
    tremor: 0.07797571096744874
  label: down
  faults: []
- name: sphere-down-15
  object:
    shape: sphere
    mass: 0.36288734165345055
    friction: 1.2219939375168685
  grasp_force: 1.8840226457944
  sensor_noise: 1.9762920220285733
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
    magnitude: 1.323958324929242
    onset: 0.5
    duration: 1.540386876599245
    rise: 0.3600811895329724
    off_axis_deg: 19.628400147537107
    tremor: 0.07037748191595575
  label: down
  faults: []
- name: sphere-down-16
  object:
    shape: sphere
    mass: 0.4522175492344722
    friction: 1.0096498054273948
  grasp_force: 1.8899835958838391
  sensor_noise: 1.2284116029181862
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
    magnitude: 1.3337485397995539
    onset: 0.5
    duration: 2.1435042501344572
    rise: 0.7325691270397059
    off_axis_deg: 4.698067418060756
    tremor: 0.054195857022070484
  label: down
  faults: []
- name: sphere-down-17
  object:
    shape: sphere
    mass: 0.061147013429280625
    friction: 1.262215272287011
  grasp_force: 2.0868420952418383
  sensor_noise: 0.7039608637348818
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
    magnitude: 3.827195925529613
    onset: 0.5
    duration: 2.1702039958419626
    rise: 0.7902634370205928
    off_axis_deg: 19.620649305176272
    tremor: 0.05979165519446762
  label: down
  faults: []
- name: sphere-down-18
  object:
    shape: sphere
    mass: 0.32452908745055375
    friction: 1.266084798872217
  grasp_force: 1.8655302817300712
  sensor_noise: 1.1005126366676652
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
    magnitude: 1.8093390701739311
    onset: 0.5
    duration: 1.6240876662299528
    rise: 0.7672788433852775
    off_axis_deg: 1.5543347719349265
    tremor: 0.021746804940529822
  label: down
  faults: []
- name: sphere-down-19
  object:
    shape: sphere
    mass: 0.47678015798331785
    friction: 1.103887551838026
  grasp_force: 1.7333098039385548
  sensor_noise: 0.612228449446137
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
    magnitude: 2.6135536864300546
    onset: 0.5
    duration: 1.852542656643515
    rise: 0.7404393284201041
    off_axis_deg: 19.11113613243869
    tremor: 0.04640706507928643
  label: down
  faults: []
- name: sphere-down-20
  object:
    shape: sphere
    mass: 0.44839486446123555
    friction: 0.7270118011895131
  grasp_force: 1.7724853123526516
  sensor_noise: 0.8280823824371542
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
    magnitude: 3.8192164693391906
    onset: 0.5
    duration: 1.4732805012962396
    rise: 0.5604294245226825
    off_axis_deg: 1.879634708688931
    tremor: 0.04617066005815808
  label: down
  faults: []
- name: sphere-down-21
  object:
    shape: sphere
    mass: 0.30629035215002726
    friction: 1.1502398336700819
  grasp_force: 1.7994270538106472
  sensor_noise: 1.9234737826772703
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
    magnitude: 4.470035084291782
    onset: 0.5
    duration: 1.5790076883679052
    rise: 0.42123363924119367
    off_axis_deg: 3.572084706716767
    tremor: 0.010348926804006871
  label: down
  faults: []
- name: sphere-down-22
  object:
    shape: sphere
    mass: 0.21232780487003844
    friction: 1.0088372144398954
  grasp_force: 2.264789551054535
  sensor_noise: 1.6184431693906378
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
    magnitude: 3.3068619105374806
    onset: 0.5
    duration: 1.6833240029240275
    rise: 0.5768006401597577
    off_axis_deg: 6.219606879191346
    tremor: 0.02689986416210755
  label: down
  faults: []
- name: sphere-down-23
  object:
    shape: sphere
    mass: 0.2456935002002258
    friction: 0.5155423771262623
  grasp_force: 1.8906951978461928
  sensor_noise: 1.081430533041055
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
    magnitude: 2.927883735837819
    onset: 0.5
    duration: 1.7569638079580008
    rise: 0.6456319376718018
    off_axis_deg: 4.3499800552442665
    tremor: 0.02002983937326409
  label: down
  faults: []
- name: sphere-joint_grasp-0
  object:
    shape: sphere
    mass: 0.4324609578431254
    friction: 1.2882248943908605
  grasp_force: 1.9822761310016528
  sensor_noise: 0.8783389226223346
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.23512718124464135
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.021768182394944057
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-1
  object:
    shape: sphere
    mass: 0.4658475224171924
    friction: 1.3213400639383268
  grasp_force: 1.946650456517648
  sensor_noise: 0.5734234972594816
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.27684341232580145
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06368347691104537
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-2
  object:
    shape: sphere
    mass: 0.25688966642024696
    friction: 0.8386294481084439
  grasp_force: 2.133360473819396
  sensor_noise: 0.5060602167941127
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.25451088677807215
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08634747484289658
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-3
  object:
    shape: sphere
    mass: 0.3865005095782453
    friction: 1.0358232879920681
  grasp_force: 2.1802115549983925
  sensor_noise: 0.6644671991211099
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.35376571134199986
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08070097984636061
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-4
  object:
    shape: sphere
    mass: 0.3041989708578926
    friction: 0.586766793953547
  grasp_force: 2.1493235420476564
  sensor_noise: 1.5449568701865517
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2344330291639809
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09471071996220129
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-5
  object:
    shape: sphere
    mass: 0.4299898721289809
    friction: 0.9883404516183656
  grasp_force: 1.799121512563746
  sensor_noise: 0.7583464409203182
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1391352650365616
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.035713600191719
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-6
  object:
    shape: sphere
    mass: 0.47595733251734695
    friction: 0.7489922814008099
  grasp_force: 2.2999018870491303
  sensor_noise: 1.280777175854753
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1024925000024354
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03819010625960767
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-7
  object:
    shape: sphere
    mass: 0.23938534211205498
    friction: 1.4566772172964324
  grasp_force: 2.1943280001973617
  sensor_noise: 1.9581331280070455
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4991888201543897
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06502325552444127
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-8
  object:
    shape: sphere
    mass: 0.20154368767364544
    friction: 1.2937786011162116
  grasp_force: 2.26702392536564
  sensor_noise: 1.0716189920361305
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.23906503377161648
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.026188520728390046
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-9
  object:
    shape: sphere
    mass: 0.3417700213774064
    friction: 0.8260611362579113
  grasp_force: 1.9112513347773685
  sensor_noise: 1.9183902320597692
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15274410811457162
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04201839179896641
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-10
  object:
    shape: sphere
    mass: 0.4032053695734644
    friction: 1.1887833854657626
  grasp_force: 2.0558402724821474
  sensor_noise: 1.3331820105280696
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4591739976694853
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06112107383988499
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-11
  object:
    shape: sphere
    mass: 0.37698137620292593
    friction: 1.3869866023911959
  grasp_force: 1.9224699963184542
  sensor_noise: 1.1725873687451736
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.21747979724307376
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.046859066484725896
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-12
  object:
    shape: sphere
    mass: 0.19527048348291104
    friction: 0.5565436411220825
  grasp_force: 2.2727710976805886
  sensor_noise: 1.4783658929191237
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1641055643791657
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.051304118540256294
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-13
  object:
    shape: sphere
    mass: 0.3831171225275839
    friction: 1.4487900935410756
  grasp_force: 2.2067680323248875
  sensor_noise: 1.224962835720219
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3542519175944644
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09597456483950118
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-14
  object:
    shape: sphere
    mass: 0.26289574604672533
    friction: 1.1837718663127559
  grasp_force: 1.7479336702950863
  sensor_noise: 0.6510315635302193
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.20193001829696733
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0900405852123677
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-15
  object:
    shape: sphere
    mass: 0.43912100177907576
    friction: 1.1662745208926104
  grasp_force: 1.9195037779158646
  sensor_noise: 1.0010883575697531
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2334986229974043
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09985516705179218
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-16
  object:
    shape: sphere
    mass: 0.12199840865758178
    friction: 1.0242047662370655
  grasp_force: 1.9305358581014325
  sensor_noise: 0.9941354922881737
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.45876504846982835
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09407875705938279
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-17
  object:
    shape: sphere
    mass: 0.21150736699988393
    friction: 0.6992766896438085
  grasp_force: 2.2734945899391246
  sensor_noise: 1.5016056377391704
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.41740656777359886
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05717080928766749
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-18
  object:
    shape: sphere
    mass: 0.1985904866970279
    friction: 1.431556544321396
  grasp_force: 2.074684840263406
  sensor_noise: 0.7181163901628785
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.43359917771030154
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.059633061917613805
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-19
  object:
    shape: sphere
    mass: 0.12486332306844054
    friction: 1.2007965739487625
  grasp_force: 1.7476029524826335
  sensor_noise: 1.7806426232737649
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.18222697411916144
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0949507547570965
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-20
  object:
    shape: sphere
    mass: 0.4789134001390066
    friction: 1.1919877831071894
  grasp_force: 1.8220819543444062
  sensor_noise: 1.3990373853646467
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.41290053872377797
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05387368235753674
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-21
  object:
    shape: sphere
    mass: 0.17069850650335566
    friction: 1.02263743643831
  grasp_force: 2.053662748917575
  sensor_noise: 1.9405872570677076
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3730098989054461
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.060742927405533234
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-22
  object:
    shape: sphere
    mass: 0.06884741427468843
    friction: 0.7741190803714295
  grasp_force: 1.94277782194437
  sensor_noise: 1.6227474364319747
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15264300521135987
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07894480219808532
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-23
  object:
    shape: sphere
    mass: 0.22203657782147207
    friction: 0.8031798830247031
  grasp_force: 2.2718840949952575
  sensor_noise: 1.9841898327950198
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4702098366910392
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07515417843648554
  label: joint_grasp
  faults: []
- name: sphere-twist-0
  object:
    shape: sphere
    mass: 0.3254637954051416
    friction: 1.0402856376913512
  grasp_force: 1.7265179978553975
  sensor_noise: 0.9580807440740361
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
    magnitude: 0.010882204770918112
    onset: 0.5
    duration: 1.2253543103644517
    rise: 0.5883307754886051
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-1
  object:
    shape: sphere
    mass: 0.24858982678912245
    friction: 1.2567013848792623
  grasp_force: 2.0050266474803693
  sensor_noise: 1.6543918808823423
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
    magnitude: 0.02282602222147082
    onset: 0.5
    duration: 1.433643497103608
    rise: 0.4631725411379467
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-2
  object:
    shape: sphere
    mass: 0.40484089245402954
    friction: 0.8966818688388869
  grasp_force: 1.9589152191217731
  sensor_noise: 1.5898982672580704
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
    magnitude: 0.029078632912819327
    onset: 0.5
    duration: 1.2003323307705374
    rise: 0.23994332824882086
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-3
  object:
    shape: sphere
    mass: 0.3937753297427544
    friction: 0.5765365249229757
  grasp_force: 1.7115953504814068
  sensor_noise: 1.3447331196701586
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
    magnitude: 0.011857147048437173
    onset: 0.5
    duration: 1.0681159239968467
    rise: 0.33911118140478963
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-4
  object:
    shape: sphere
    mass: 0.14802045216478044
    friction: 1.3405225515525183
  grasp_force: 2.2459419622569166
  sensor_noise: 1.5881660796238808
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
    magnitude: 0.015793280283943386
    onset: 0.5
    duration: 1.3966512694247495
    rise: 0.3439675293194847
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-5
  object:
    shape: sphere
    mass: 0.3253851589729737
    friction: 1.0081842522309685
  grasp_force: 1.9094947852918644
  sensor_noise: 0.6728089525421417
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
    magnitude: 0.02243864930290567
    onset: 0.5
    duration: 1.419574352960006
    rise: 0.48595147761802165
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-6
  object:
    shape: sphere
    mass: 0.2487116453011975
    friction: 1.138125582439558
  grasp_force: 1.8336964599459535
  sensor_noise: 1.5442760152650234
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
    magnitude: 0.03339345125050967
    onset: 0.5
    duration: 1.2945393052884826
    rise: 0.25803499087535625
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-7
  object:
    shape: sphere
    mass: 0.13247327797827713
    friction: 1.3184175912981786
  grasp_force: 2.2022962939835766
  sensor_noise: 1.1647586186730183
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
    magnitude: 0.022466080207604572
    onset: 0.5
    duration: 1.015827189736351
    rise: 0.32602430284322576
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-8
  object:
    shape: sphere
    mass: 0.05134269326214144
    friction: 0.9496068675445757
  grasp_force: 2.0211770779203375
  sensor_noise: 1.2673746942071342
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
    magnitude: 0.022362614442981738
    onset: 0.5
    duration: 1.329791505073545
    rise: 0.5196284193684494
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-9
  object:
    shape: sphere
    mass: 0.18624354883551614
    friction: 1.3834058240523488
  grasp_force: 1.8675013103756657
  sensor_noise: 0.8382366140058168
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
    magnitude: 0.027739363339444996
    onset: 0.5
    duration: 1.6590352878579435
    rise: 0.530241278450216
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-10
  object:
    shape: sphere
    mass: 0.35557753550436216
    friction: 0.9620608776524165
  grasp_force: 2.217956863792215
  sensor_noise: 1.2184073620743885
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
    magnitude: 0.02545506190363072
    onset: 0.5
    duration: 1.0421816998821682
    rise: 0.24609356829273624
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-11
  object:
    shape: sphere
    mass: 0.3245370043138522
    friction: 0.7203794763956982
  grasp_force: 1.8817210516992455
  sensor_noise: 1.1651940404951673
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
    magnitude: 0.02143680951471781
    onset: 0.5
    duration: 1.5761422991230591
    rise: 0.4557211740600509
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-12
  object:
    shape: sphere
    mass: 0.1999963654369079
    friction: 0.8279083797448961
  grasp_force: 2.2300155744088785
  sensor_noise: 0.8044886377515141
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
    magnitude: 0.029163244115736744
    onset: 0.5
    duration: 1.0053340223110916
    rise: 0.3210543463722063
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-13
  object:
    shape: sphere
    mass: 0.10881543940548771
    friction: 1.4726319515483994
  grasp_force: 2.115043397469315
  sensor_noise: 1.6710122691095595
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
    magnitude: 0.02355750191376487
    onset: 0.5
    duration: 1.522134776319013
    rise: 0.3479422450658737
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-14
  object:
    shape: sphere
    mass: 0.4070163129650139
    friction: 0.6330686231551998
  grasp_force: 1.7781435521390523
  sensor_noise: 0.8413918275646337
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
    magnitude: 0.02068167845316644
    onset: 0.5
    duration: 1.0028421105627379
    rise: 0.38868919856700435
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-15
  object:
    shape: sphere
    mass: 0.16768666271139657
    friction: 1.3292128553390796
  grasp_force: 2.0055234981237264
  sensor_noise: 0.5121338731856224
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
    magnitude: 0.02912967428542087
    onset: 0.5
    duration: 1.5289502400690083
    rise: 0.49408552228881564
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-16
  object:
    shape: sphere
    mass: 0.1663000375312388
    friction: 0.8013091036752834
  grasp_force: 2.1494430952154233
  sensor_noise: 0.8516684856472945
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
    magnitude: 0.02134529975056513
    onset: 0.5
    duration: 1.4432482045141588
    rise: 0.39389697593277057
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-17
  object:
    shape: sphere
    mass: 0.4857696435345807
    friction: 0.8340392359969799
  grasp_force: 1.792022929799339
  sensor_noise: 1.8119039180669085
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
    magnitude: 0.026345786178713367
    onset: 0.5
    duration: 1.2928499724916103
    rise: 0.24401237719665414
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-18
  object:
    shape: sphere
    mass: 0.09473944201503151
    friction: 0.991371721380741
  grasp_force: 1.9094074726313286
  sensor_noise: 0.9897064240981968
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
    magnitude: 0.01864320049435878
    onset: 0.5
    duration: 1.2491935022469065
    rise: 0.2278095468404546
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-19
  object:
    shape: sphere
    mass: 0.28238083019047633
    friction: 0.6246439317815786
  grasp_force: 1.7579151438169316
  sensor_noise: 1.1611160307511041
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
    magnitude: 0.02223842624253018
    onset: 0.5
    duration: 1.3754964010775252
    rise: 0.41313336234999704
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-20
  object:
    shape: sphere
    mass: 0.1710579396472167
    friction: 0.8171949597562488
  grasp_force: 1.806114561587996
  sensor_noise: 1.0476081929860144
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
    magnitude: 0.03559371397349818
    onset: 0.5
    duration: 1.1930505328493253
    rise: 0.287499901569249
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-21
  object:
    shape: sphere
    mass: 0.07643889968518305
    friction: 0.9532555970683734
  grasp_force: 2.0311686363160537
  sensor_noise: 1.234941677571314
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
    magnitude: 0.024108161709706973
    onset: 0.5
    duration: 1.3973793809894337
    rise: 0.3777581071971118
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-22
  object:
    shape: sphere
    mass: 0.3075263428519687
    friction: 1.0437842588603559
  grasp_force: 1.7137990721915957
  sensor_noise: 0.5428589525907267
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
    magnitude: 0.014214119840174594
    onset: 0.5
    duration: 1.5365503393697906
    rise: 0.46788543985185094
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-23
  object:
    shape: sphere
    mass: 0.228033321499445
    friction: 1.2605984171930602
  grasp_force: 2.246330344631397
  sensor_noise: 1.3926103087722812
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
    magnitude: 0.0229998468720162
    onset: 0.5
    duration: 0.9942134536296519
    rise: 0.24357176456544596
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-bump-0
  object:
    shape: sphere
    mass: 0.22927099968891318
    friction: 0.7071926240399325
  grasp_force: 2.2402783009764518
  sensor_noise: 1.9424202658828424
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
    magnitude: 3.8237221779175368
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
    mass: 0.37684447671654814
    friction: 0.7530155005476136
  grasp_force: 1.9847468069638006
  sensor_noise: 1.9579121152896501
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
    magnitude: 6.099931043071262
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
    mass: 0.11350031034094658
    friction: 0.5579059641015021
  grasp_force: 2.1962649680615662
  sensor_noise: 1.4760520255831602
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
    magnitude: 8.38521329694602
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
    mass: 0.06831520518949863
    friction: 1.4435590844319726
  grasp_force: 2.1137846558167652
  sensor_noise: 1.773928569885697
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
    magnitude: 5.460870798909102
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
    mass: 0.31075004949285534
    friction: 0.8646242218075811
  grasp_force: 1.714542814035127
  sensor_noise: 0.5510905735125647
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
    magnitude: 7.20511434272831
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
    mass: 0.21689653497510247
    friction: 0.6499180607942315
  grasp_force: 2.0470036127656073
  sensor_noise: 1.7981250018540615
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
    magnitude: 4.7932122325571624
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
    mass: 0.24327767137279332
    friction: 0.8602522950232582
  grasp_force: 1.7334689669647765
  sensor_noise: 1.9047182883066878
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
    magnitude: 9.508239182897723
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
    mass: 0.4457974244685803
    friction: 0.7035470300598957
  grasp_force: 2.152752544567038
  sensor_noise: 1.0175991268151725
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
    magnitude: 4.800805249519762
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
    mass: 0.14291204845346167
    friction: 1.3087890343776696
  grasp_force: 2.27546018185702
  sensor_noise: 1.7807922630464974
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
    magnitude: 6.190922973644327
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
    mass: 0.2322391936517803
    friction: 0.9693939807046255
  grasp_force: 1.8036187074987533
  sensor_noise: 0.8249511393029783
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
    magnitude: 4.906810438043972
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
    mass: 0.33695384477853263
    friction: 0.7775445785477233
  grasp_force: 1.8685870664001127
  sensor_noise: 1.079910925161993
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
    magnitude: 3.40619892111911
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
    mass: 0.2060252502599883
    friction: 1.1405651912468375
  grasp_force: 2.2054155286091968
  sensor_noise: 1.0932754619187528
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
    magnitude: 4.418757953513632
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
    mass: 0.2165900724277784
    friction: 1.0978678866802796
  grasp_force: 2.210938665364977
  sensor_noise: 0.5751175361629055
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
    magnitude: 9.641269006324803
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
    mass: 0.16264788907428357
    friction: 1.1475011697211435
  grasp_force: 1.72461383739824
  sensor_noise: 0.9480659538619798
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
    magnitude: 9.906831037154925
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
    mass: 0.26464790387841386
    friction: 0.7920338956808292
  grasp_force: 1.7124303140042334
  sensor_noise: 1.5285395204109822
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
    magnitude: 9.417336354096188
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
    mass: 0.46620180354492025
    friction: 1.2001469056062353
  grasp_force: 2.2093478603222514
  sensor_noise: 1.9287028652911444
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
    magnitude: 5.4649469047400885
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-16
  object:
    shape: sphere
    mass: 0.2660143155221303
    friction: 0.8750254648868755
  grasp_force: 2.0471575463078757
  sensor_noise: 0.9998035240838148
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
    magnitude: 9.125610180592146
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-17
  object:
    shape: sphere
    mass: 0.29864744907326857
    friction: 1.4433081574715971
  grasp_force: 2.0082581395692083
  sensor_noise: 0.7276283571382878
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
    magnitude: 9.577267012820991
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-18
  object:
    shape: sphere
    mass: 0.49953031786591673
    friction: 0.6602920129482135
  grasp_force: 1.9323942195661234
  sensor_noise: 0.6381506091159952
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
    magnitude: 4.902409904611806
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-19
  object:
    shape: sphere
    mass: 0.45470859459503904
    friction: 1.1985114405249253
  grasp_force: 2.137162575819796
  sensor_noise: 0.534390321780619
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
    magnitude: 3.227111697519095
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-20
  object:
    shape: sphere
    mass: 0.3080911208811568
    friction: 1.3134762376037101
  grasp_force: 2.037394664431203
  sensor_noise: 0.593452438655371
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
    magnitude: 3.173951512974866
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-21
  object:
    shape: sphere
    mass: 0.08593778695638882
    friction: 0.71865597445313
  grasp_force: 2.0636662201061933
  sensor_noise: 1.3690488768009716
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
    magnitude: 3.906383930667016
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-22
  object:
    shape: sphere
    mass: 0.3825978714594461
    friction: 1.0083260675619314
  grasp_force: 2.0917630874583875
  sensor_noise: 1.3066201119596998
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
    magnitude: 7.793183868873901
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-23
  object:
    shape: sphere
    mass: 0.4699914213092907
    friction: 1.3615575074506694
  grasp_force: 2.2231616264353278
  sensor_noise: 1.19736341113574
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
    magnitude: 7.4344305731262335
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
    mass: 0.21722929667671287
    friction: 1.0671244350040276
  grasp_force: 1.8205536215588356
  sensor_noise: 1.755391610246217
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
    magnitude: 6.238438106207029
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.5919123189301962
    tremor: 0.03989815122308604
    rate: 7.823152285529423
  label: back
  faults: []
- name: sphere-insist-1
  object:
    shape: sphere
    mass: 0.39271668481598704
    friction: 1.0328379245381418
  grasp_force: 1.9987170275746613
  sensor_noise: 0.63366331233244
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
    magnitude: 7.334465740412108
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.4296003826927
    tremor: 0.0565821667913306
    rate: 4.569280157224812
  label: back
  faults: []
- name: sphere-insist-2
  object:
    shape: sphere
    mass: 0.2426450367387067
    friction: 1.2672449763292577
  grasp_force: 2.0383041995184854
  sensor_noise: 1.3155984722603646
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
    magnitude: 6.873165012086685
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.7574845854788235
    tremor: 0.04770357313559115
    rate: 7.343304617151815
  label: back
  faults: []
- name: sphere-insist-3
  object:
    shape: sphere
    mass: 0.4222499301220493
    friction: 1.2017087991460977
  grasp_force: 1.7859176516319273
  sensor_noise: 1.2454370513612458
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
    magnitude: 6.979736506607818
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.453224288533375
    tremor: 0.03977135932582714
    rate: 2.2244064331255737
  label: back
  faults: []
- name: sphere-insist-4
  object:
    shape: sphere
    mass: 0.46410523354976235
    friction: 0.9443765087752458
  grasp_force: 1.757555079012142
  sensor_noise: 1.8394042985065187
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
    magnitude: 6.269151405493886
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.015964972473022
    tremor: 0.014258112154675286
    rate: 2.2411027956765075
  label: back
  faults: []
- name: sphere-insist-5
  object:
    shape: sphere
    mass: 0.11421752386825897
    friction: 0.5435672085142293
  grasp_force: 1.9082770854615045
  sensor_noise: 1.4846146524366255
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
    magnitude: 4.899076328326235
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.136761986051712
    tremor: 0.04661920303263788
    rate: 6.242046915540683
  label: back
  faults: []
- name: sphere-insist-6
  object:
    shape: sphere
    mass: 0.4056285071737594
    friction: 0.5820227837918635
  grasp_force: 2.049235754390698
  sensor_noise: 1.7543787549344783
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
    magnitude: 6.251011553374067
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.3003512533909358
    tremor: 0.034879592536653695
    rate: 3.2076639443384973
  label: back
  faults: []
- name: sphere-insist-7
  object:
    shape: sphere
    mass: 0.3797057449170914
    friction: 1.0966226706613276
  grasp_force: 2.2105056261424476
  sensor_noise: 1.043978061086351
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
    magnitude: 4.309514312240475
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.143406166196492
    tremor: 0.0420511262277492
    rate: 8.691136146358788
  label: back
  faults: []
- name: sphere-insist-8
  object:
    shape: sphere
    mass: 0.3991622443034265
    friction: 1.4775585946863634
  grasp_force: 2.2204707404279307
  sensor_noise: 1.3857779784520774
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
    magnitude: 7.665642113027583
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.051286276887222
    tremor: 0.015189120713400062
    rate: 5.0571032277205346
  label: back
  faults: []
- name: sphere-insist-9
  object:
    shape: sphere
    mass: 0.48927715545630496
    friction: 1.075914009557399
  grasp_force: 1.9484634843245334
  sensor_noise: 1.8877389396013904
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
    magnitude: 6.3525851654553
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.2779854912574615
    tremor: 0.05239772430037515
    rate: 2.3429224713972836
  label: back
  faults: []
- name: sphere-insist-10
  object:
    shape: sphere
    mass: 0.2319649383736508
    friction: 0.6235252432931754
  grasp_force: 1.8115877821399011
  sensor_noise: 0.9084093681363443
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
    magnitude: 5.346870532604743
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.590297563166618
    tremor: 0.03125864356826793
    rate: 9.313384514265078
  label: back
  faults: []
- name: sphere-insist-11
  object:
    shape: sphere
    mass: 0.36593575928518945
    friction: 0.7615965464265405
  grasp_force: 1.7667820015652433
  sensor_noise: 1.2084697004553169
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
    magnitude: 5.9299195989491
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.6065312230167828
    tremor: 0.05541025829553583
    rate: 5.607588038325413
  label: back
  faults: []
- name: sphere-insist-12
  object:
    shape: sphere
    mass: 0.06634327021920416
    friction: 0.7183301367917511
  grasp_force: 2.2982783887594525
  sensor_noise: 1.4589243596479136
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
    magnitude: 7.173390193277999
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.72376185560264
    tremor: 0.06159621990684423
    rate: 8.31274772174038
  label: back
  faults: []
- name: sphere-insist-13
  object:
    shape: sphere
    mass: 0.1744969181877869
    friction: 1.200377990498858
  grasp_force: 2.2366271627141363
  sensor_noise: 1.0259357641210571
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
    magnitude: 4.779319766615831
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.904003120370774
    tremor: 0.06903276709395524
    rate: 2.03872809230858
  label: back
  faults: []
- name: sphere-insist-14
  object:
    shape: sphere
    mass: 0.34571026892648576
    friction: 0.5472453800055349
  grasp_force: 2.2644577587489785
  sensor_noise: 0.6942279492347669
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
    magnitude: 5.280174044272077
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.33099019254638984
    tremor: 0.00283136817530794
    rate: 7.405037213898741
  label: back
  faults: []
- name: sphere-insist-15
  object:
    shape: sphere
    mass: 0.31114697504667393
    friction: 0.7381660964496317
  grasp_force: 1.8132347434471727
  sensor_noise: 1.8824902928612226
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
    magnitude: 4.780918276774219
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.70904633267659
    tremor: 0.028089323304793492
    rate: 3.806382929990618
  label: back
  faults: []
- name: sphere-insist-16
  object:
    shape: sphere
    mass: 0.40710371129726364
    friction: 1.3162446723828882
  grasp_force: 2.0695233087772027
  sensor_noise: 1.1824087575782554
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
    magnitude: 5.4666469167118645
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.826748018617317
    tremor: 0.004084563225433886
    rate: 4.005239148520489
  label: back
  faults: []
- name: sphere-insist-17
  object:
    shape: sphere
    mass: 0.08223144684232676
    friction: 0.7531208188084705
  grasp_force: 1.8915097370580036
  sensor_noise: 0.6755617794349071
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
    magnitude: 5.231277010973343
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.794075952206388
    tremor: 0.05375263783166994
    rate: 4.054427537135839
  label: back
  faults: []
- name: sphere-insist-18
  object:
    shape: sphere
    mass: 0.4302602323067438
    friction: 0.8718972648340076
  grasp_force: 1.9300196551992075
  sensor_noise: 0.9063657032282055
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
    magnitude: 7.321856110333604
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.425889320039197
    tremor: 0.021930632785180527
    rate: 7.58561063709126
  label: back
  faults: []
- name: sphere-insist-19
  object:
    shape: sphere
    mass: 0.11983194059939087
    friction: 0.9859049428996766
  grasp_force: 2.123362583208398
  sensor_noise: 1.117529531632535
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
    magnitude: 5.534827783154784
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.292276337904976
    tremor: 0.07058710443215996
    rate: 7.220575677255822
  label: back
  faults: []
- name: sphere-insist-20
  object:
    shape: sphere
    mass: 0.12571290888118522
    friction: 0.7966937561816199
  grasp_force: 2.228398447465344
  sensor_noise: 0.9190014451835896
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
    magnitude: 4.302422578172839
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.105100778759496
    tremor: 0.07642161221106057
    rate: 4.0972500189160534
  label: back
  faults: []
- name: sphere-insist-21
  object:
    shape: sphere
    mass: 0.07910801406190379
    friction: 0.728269989292427
  grasp_force: 1.7200264990636025
  sensor_noise: 1.046601810633319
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
    magnitude: 5.624091894883406
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.853225007477551
    tremor: 0.0717364555450008
    rate: 7.154674836250808
  label: back
  faults: []
- name: sphere-insist-22
  object:
    shape: sphere
    mass: 0.2693383742039988
    friction: 1.2171783024813194
  grasp_force: 2.1447074592887345
  sensor_noise: 1.4918704112722498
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
    magnitude: 7.525128453221376
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.463625790571403
    tremor: 0.007527525417879088
    rate: 4.604196972508579
  label: back
  faults: []
- name: sphere-insist-23
  object:
    shape: sphere
    mass: 0.23137277847543564
    friction: 0.7853602279286174
  grasp_force: 2.2088932827616805
  sensor_noise: 1.8222216637928654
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
    magnitude: 6.434610157938923
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.8576311098503746
    tremor: 0.001958057505356914
    rate: 5.570778070511156
  label: back
  faults: []
- name: sphere-approach-0
  object:
    shape: sphere
    mass: 0.19784533232746637
    friction: 0.7413921543762639
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.743695323758722
    displacement:
    - 0.22621999247348684
    - 0.28008219073282675
    - 0.011394078130636818
    turn_deg:
    - -14.546106263718835
    - 1.7121415329597478
    - -50.32310305725919
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8457262001384203
    duration: 1.7349791998271629
    rise: 0.38304432174913483
    off_axis_deg: 11.88660177318532
    tremor: 0.027946551719688212
  label: approach
  faults: []
- name: sphere-approach-1
  object:
    shape: sphere
    mass: 0.40342780085247787
    friction: 0.8633667377308532
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1254818148254169
    displacement:
    - -0.08061899223644445
    - -0.4734040242891287
    - -0.34284619584259113
    turn_deg:
    - 21.259935957423412
    - 19.212586055446486
    - 51.44384592918439
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.204038409070127
    onset: 1.6664688990839571
    duration: 1.451410942983246
    rise: 0.49760690173158995
    off_axis_deg: 4.219763722815557
    tremor: 0.05990278556272793
  label: approach
  faults: []
- name: sphere-approach-2
  object:
    shape: sphere
    mass: 0.09998391583755187
    friction: 0.7912768119685364
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.5763761067769007
    displacement:
    - -0.028230437733023646
    - 0.16779255837847992
    - 0.14556511198780975
    turn_deg:
    - -16.762649182586184
    - -24.53698563549404
    - 13.458966094739608
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.310477849286577
    onset: 1.6196682640107538
    duration: 1.3925452367090707
    rise: 0.5160529634278763
    off_axis_deg: 7.258516585268775
    tremor: 0.029273822344842167
  label: approach
  faults: []
- name: sphere-approach-3
  object:
    shape: sphere
    mass: 0.3229392301833218
    friction: 0.9711970028974464
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.3201070516934457
    displacement:
    - -0.11363618075993953
    - -0.5266101977982408
    - -0.25613794077984703
    turn_deg:
    - 6.663840707066401
    - 22.764764540441234
    - 0.1552359278690716
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.108149995957843
    onset: 2.179007182173762
    duration: 1.7806946547360853
    rise: 0.5355784213838845
    off_axis_deg: 13.940489062462838
    tremor: 0.04124378672315829
  label: approach
  faults: []
- name: sphere-approach-4
  object:
    shape: sphere
    mass: 0.15403754267191688
    friction: 0.832205285012367
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9910369467332447
    displacement:
    - -0.31704549088257
    - -0.3402353320539179
    - 0.2292754975407121
    turn_deg:
    - 1.2465900691081775
    - -15.459227405589237
    - 40.25147091380015
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.82467175925732
    onset: 2.187958702992768
    duration: 1.7226736826502675
    rise: 0.31442266055288987
    off_axis_deg: 17.17026154283628
    tremor: 0.05101018045966216
  label: approach
  faults: []
- name: sphere-approach-5
  object:
    shape: sphere
    mass: 0.4877255630068694
    friction: 0.5750825938515494
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0997879244010254
    displacement:
    - -0.34265645760532704
    - -0.12885805501549577
    - -0.3456254661574162
    turn_deg:
    - 0.6197402333486214
    - 0.4284586086509422
    - -16.60983825450286
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9917299443869783
    onset: 2.3219245293965187
    duration: 2.230208988519644
    rise: 0.7679979587857912
    off_axis_deg: 15.302211646088416
    tremor: 0.06457271010346817
  label: approach
  faults: []
- name: sphere-approach-6
  object:
    shape: sphere
    mass: 0.42399978097824903
    friction: 0.7358737990387945
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.607004504534882
    displacement:
    - -0.07511832201025498
    - -0.10467462499843494
    - -0.15875951434888963
    turn_deg:
    - -3.578839267600265
    - 3.475514112251555
    - -1.960127445584476
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5124026674843085
    onset: 1.7117430935584188
    duration: 1.8516718805050527
    rise: 0.7603030816708019
    off_axis_deg: 15.648686249207433
    tremor: 0.07320529261299787
  label: approach
  faults: []
- name: sphere-approach-7
  object:
    shape: sphere
    mass: 0.48065251326488745
    friction: 0.6400338081147443
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6508277128760682
    displacement:
    - -0.13495913462093204
    - -0.1636606342002654
    - -0.12226473763546516
    turn_deg:
    - -0.7294381478457245
    - 5.179169065162964
    - 33.60461764821284
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.51180588006853
    duration: 1.8904729618418845
    rise: 0.6083819520678782
    off_axis_deg: 15.355322518407068
    tremor: 0.001710532547201238
  label: approach
  faults: []
- name: sphere-approach-8
  object:
    shape: sphere
    mass: 0.13746675776312917
    friction: 1.3477696425590673
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0391325441573616
    displacement:
    - 0.13105664916986795
    - -0.27170596200218017
    - 0.3730073016497109
    turn_deg:
    - 1.2768261127004892
    - -3.1183902558429932
    - -77.51155394692958
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.2770980404967203
    duration: 2.012988389374596
    rise: 0.7213590734332458
    off_axis_deg: 15.863807137929754
    tremor: 0.040105425568187386
  label: approach
  faults: []
- name: sphere-approach-9
  object:
    shape: sphere
    mass: 0.36382465945945136
    friction: 1.0575566388277557
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6721166109924289
    displacement:
    - -0.1830212223405742
    - 0.18342451399665766
    - 0.06525739572350299
    turn_deg:
    - -5.0752584993783305
    - -20.224087876834215
    - 78.75091793211809
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5470948223226797
    onset: 1.9841894011110641
    duration: 1.7297403652926722
    rise: 0.3462991396646481
    off_axis_deg: 15.146585414319233
    tremor: 0.007968484080443546
  label: approach
  faults: []
- name: sphere-approach-10
  object:
    shape: sphere
    mass: 0.2348343190434108
    friction: 0.5272166308883504
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9934369314597772
    displacement:
    - 0.20555839996340472
    - -0.2422438472916918
    - -0.1405136035388948
    turn_deg:
    - -0.12360031875007446
    - -9.312765186198387
    - 64.715177122673
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0749422753881896
    onset: 1.6078797736409731
    duration: 2.0601426546627093
    rise: 0.6103371521934875
    off_axis_deg: 10.562704791485855
    tremor: 0.01328481600574884
  label: approach
  faults: []
- name: sphere-approach-11
  object:
    shape: sphere
    mass: 0.4043798194540354
    friction: 1.297927131891726
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6396607127668889
    displacement:
    - 0.008291838380253316
    - -0.27904729544521545
    - -0.025220788074339914
    turn_deg:
    - 7.4355000237964335
    - -20.53660882576644
    - -63.60202952202239
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.259055662831531
    onset: 1.562888120064109
    duration: 1.7693583685066323
    rise: 0.5535118612606045
    off_axis_deg: 15.381852962792163
    tremor: 0.01996787119933714
  label: approach
  faults: []
- name: sphere-approach-12
  object:
    shape: sphere
    mass: 0.13398879864572558
    friction: 1.2579510932783866
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2841621947060085
    displacement:
    - -0.23967782341320196
    - -0.4354920403353531
    - 0.3272299153697676
    turn_deg:
    - 10.669934421935448
    - -8.396554466133384
    - 74.31546648697616
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8782608328121455
    onset: 2.670288317370157
    duration: 1.852711149899516
    rise: 0.5420928472681885
    off_axis_deg: 6.304960363487955
    tremor: 0.005227690953562343
  label: approach
  faults: []
- name: sphere-approach-13
  object:
    shape: sphere
    mass: 0.38894527930442285
    friction: 0.5319195937689674
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9954920743946892
    displacement:
    - 0.5778222772285887
    - -0.053908712814986715
    - 0.01080206348246128
    turn_deg:
    - 12.766031768886778
    - -5.691662400511733
    - 88.89436008725653
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1477321764779043
    onset: 2.4518155375950763
    duration: 1.8910188723390993
    rise: 0.5757157845563157
    off_axis_deg: 10.289930971964413
    tremor: 0.009089898818637731
  label: approach
  faults: []
- name: sphere-approach-14
  object:
    shape: sphere
    mass: 0.29347120010681127
    friction: 1.171189143778041
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0187696021000563
    displacement:
    - 0.24683933737048822
    - 0.2086459983421103
    - 0.11700092348528587
    turn_deg:
    - -14.253547614341137
    - -3.6999728641058813
    - 61.65743729051633
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.354650457364792
    duration: 1.3422256105879442
    rise: 0.3446932627290048
    off_axis_deg: 16.0656927682239
    tremor: 0.027951494146619335
  label: approach
  faults: []
- name: sphere-approach-15
  object:
    shape: sphere
    mass: 0.4141615577828306
    friction: 0.6463948308591182
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0560275904501586
    displacement:
    - 0.25294791837946917
    - 0.05103290989217304
    - -0.3420066396982398
    turn_deg:
    - -4.143322779643354
    - -1.6870878339599313
    - 73.5899510559145
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4686217404910202
    onset: 2.2930607212807974
    duration: 1.847196188295308
    rise: 0.3733423154816967
    off_axis_deg: 17.959600787140786
    tremor: 0.019592480091040986
  label: approach
  faults: []
- name: sphere-approach-16
  object:
    shape: sphere
    mass: 0.3390877830436712
    friction: 0.9262512723774923
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.21961284117501
    displacement:
    - -0.3318639063953587
    - 0.04060538727173689
    - -0.3733834129278607
    turn_deg:
    - 4.308392174428566
    - 22.71914018543329
    - -78.43239820126128
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8847919071367714
    onset: 1.9788823082159213
    duration: 1.8260356627441852
    rise: 0.5099783151080695
    off_axis_deg: 1.8941632784557694
    tremor: 0.034585550573279646
  label: approach
  faults: []
- name: sphere-approach-17
  object:
    shape: sphere
    mass: 0.14345180707928412
    friction: 0.6197697142089781
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9647731901229609
    displacement:
    - 0.2870832010253162
    - -0.027754802918438796
    - -0.09728793975459814
    turn_deg:
    - 8.385647373406107
    - -9.370844504277839
    - 81.81341836686678
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.201857574072024
    onset: 1.573245098003739
    duration: 2.1188042505477567
    rise: 0.6948644104850057
    off_axis_deg: 13.003147677846778
    tremor: 0.04337051099773534
  label: approach
  faults: []
- name: sphere-approach-18
  object:
    shape: sphere
    mass: 0.13628689845682082
    friction: 0.5889851947055318
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7037150645672027
    displacement:
    - 0.18022120897237295
    - 0.11622611731945681
    - 0.1527660769075884
    turn_deg:
    - -4.905531132829778
    - 1.3057377991955217
    - 23.56492200822285
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.318972485730024
    onset: 1.626101226271496
    duration: 1.8549545099370879
    rise: 0.7020943483395634
    off_axis_deg: 13.864453194389508
    tremor: 0.06667306448209835
  label: approach
  faults: []
- name: sphere-approach-19
  object:
    shape: sphere
    mass: 0.4027921744085745
    friction: 0.7547055092273349
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0497447665762927
    displacement:
    - 0.3494384459042463
    - -0.010178680558932044
    - 0.21840323917350868
    turn_deg:
    - 1.714756475200696
    - -7.153456129100288
    - -89.66793148573193
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2650818623239344
    onset: 1.614025189628522
    duration: 1.4264290098851866
    rise: 0.5296190369220641
    off_axis_deg: 18.40007589170691
    tremor: 0.05329758549686099
  label: approach
  faults: []
- name: sphere-approach-20
  object:
    shape: sphere
    mass: 0.47869979491520614
    friction: 0.9891141533081962
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2895666268436474
    displacement:
    - -0.42621665863016484
    - 0.1229411895366315
    - 0.3315305337138735
    turn_deg:
    - -10.437402309285295
    - -12.513846546526914
    - -7.4209230815845615
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.5601710740114254
    duration: 1.839393300326389
    rise: 0.5796430820026622
    off_axis_deg: 18.785686012264236
    tremor: 0.07563643641851994
  label: approach
  faults: []
- name: sphere-approach-21
  object:
    shape: sphere
    mass: 0.05812971166293558
    friction: 1.1700054244555589
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1815878832250466
    displacement:
    - -0.11021954333608117
    - -0.1394501539893358
    - 0.3920803026266218
    turn_deg:
    - 3.57346565967501
    - 5.348178830146661
    - 63.31808396833236
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.312831397507285
    onset: 1.6990806462158887
    duration: 1.7113742555090528
    rise: 0.4632534150156914
    off_axis_deg: 18.272011441076735
    tremor: 0.07677177474651428
  label: approach
  faults: []
- name: sphere-approach-22
  object:
    shape: sphere
    mass: 0.4186729789368622
    friction: 1.3461392073775662
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8910179340982438
    displacement:
    - 0.06325799992477041
    - 0.2741025255995015
    - 0.2173397166926704
    turn_deg:
    - -3.546707722268678
    - -1.9034236829052622
    - 6.0999409599788805
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9131001310722153
    onset: 1.9519961474537524
    duration: 1.8253848997594053
    rise: 0.5103079128420185
    off_axis_deg: 19.222155409264573
    tremor: 0.04138217101184524
  label: approach
  faults: []
- name: sphere-approach-23
  object:
    shape: sphere
    mass: 0.40067861426320117
    friction: 1.0445693458403489
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0369189509272843
    displacement:
    - 0.35948704881637605
    - -0.2281610656090344
    - -0.054290393064687456
    turn_deg:
    - 27.428078662041315
    - -11.93087321608803
    - -79.52686086949346
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.7828453448295043
    duration: 1.7250072111313366
    rise: 0.2598932084283933
    off_axis_deg: 9.216483515844194
    tremor: 0.051628232799694085
  label: approach
  faults: []
- name: sphere-sequence-front-up
  object:
    shape: sphere
    mass: 0.44034055342092737
    friction: 0.8692275399479895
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
    magnitude: 2.0170550883732115
    onset: 0.5
    duration: 1.9845988810872506
    rise: 0.5403482233973553
    off_axis_deg: 9.390832749455667
    tremor: 0.0616663232602752
  - kind: pull
    direction: up
    magnitude: 3.2583944426702707
    onset: 3.28459888108725
    duration: 1.4457548416425294
    rise: 0.4135904691141091
    off_axis_deg: 2.230996514903032
    tremor: 0.07323906887717428
  - kind: pull
    direction: back
    magnitude: 2.50262226779738
    onset: 5.530353722729779
    duration: 1.7386241231325137
    rise: 0.6768569472237728
    off_axis_deg: 14.568323853309595
    tremor: 0.02251736251972875
  label: sequence
  faults: []
- name: sphere-sequence-front-down
  object:
    shape: sphere
    mass: 0.446195662967934
    friction: 1.1055108512627265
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
    magnitude: 2.743838963717836
    onset: 0.5
    duration: 1.8534212946699111
    rise: 0.44576037391097323
    off_axis_deg: 12.19326031132326
    tremor: 0.06124902338224489
  - kind: pull
    direction: down
    magnitude: 1.7445569944880366
    onset: 3.1534212946699114
    duration: 2.119919884736568
    rise: 0.7351483401124792
    off_axis_deg: 13.581810162364409
    tremor: 0.0010003743465958692
  - kind: pull
    direction: back
    magnitude: 4.745494832335632
    onset: 6.073341179406479
    duration: 1.1860772772863584
    rise: 0.25585622183428497
    off_axis_deg: 17.695589752924448
    tremor: 0.061280938555247064
  label: sequence
  faults: []
- name: sphere-sequence-front-twist
  object:
    shape: sphere
    mass: 0.18359315809923527
    friction: 0.5304362862143099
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
    magnitude: 4.36652183783529
    onset: 0.5
    duration: 1.484776007380444
    rise: 0.39684107448255274
    off_axis_deg: 5.7422161570541235
    tremor: 0.07439387732381063
  - kind: torque
    axis: roll
    magnitude: 0.022404862316092653
    onset: 2.7847760073804437
    duration: 1.2790096096445875
    rise: 0.5300264077059298
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.392629141016309
    onset: 4.863785617025031
    duration: 2.078215708165626
    rise: 0.7551346462684076
    off_axis_deg: 7.661110241183251
    tremor: 0.02762708651281601
  label: sequence
  faults: []
- name: sphere-sequence-front-bump
  object:
    shape: sphere
    mass: 0.4896753490421628
    friction: 0.9457871985470758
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
    magnitude: 4.631436309328654
    onset: 0.5
    duration: 1.7659043030195125
    rise: 0.7192036685602803
    off_axis_deg: 10.45002584525606
    tremor: 0.014820183458632839
  - kind: impulse
    direction: front
    magnitude: 6.334383157973911
    onset: 3.0659043030195123
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.272870135280714
    onset: 3.8859043030195126
    duration: 1.7424258839687674
    rise: 0.37609818458485444
    off_axis_deg: 2.246821187485266
    tremor: 0.0325584581464801
  label: sequence
  faults: []
- name: sphere-sequence-up-front
  object:
    shape: sphere
    mass: 0.10113797631063921
    friction: 0.8206549354453606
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
    magnitude: 4.509452006868841
    onset: 0.5
    duration: 1.6284424952092835
    rise: 0.5357893562047262
    off_axis_deg: 7.446112660719604
    tremor: 0.06902767260869133
  - kind: pull
    direction: front
    magnitude: 1.9669915632780999
    onset: 2.928442495209284
    duration: 1.9138198444399344
    rise: 0.6961518794536479
    off_axis_deg: 1.2605360900570717
    tremor: 0.0007769999156204044
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.642262339649218
    duration: 1.5945952052500887
    rise: 0.6480923922956359
    off_axis_deg: 11.033627042220804
    tremor: 0.01640597686809576
  label: sequence
  faults: []
- name: sphere-sequence-up-down
  object:
    shape: sphere
    mass: 0.09834526258919996
    friction: 0.6497936422868379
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
    magnitude: 2.2709703176901654
    onset: 0.5
    duration: 1.8372020942830052
    rise: 0.42790572326711374
    off_axis_deg: 6.6625517753496215
    tremor: 0.06546077190646493
  - kind: pull
    direction: down
    magnitude: 4.626103621243567
    onset: 3.137202094283005
    duration: 1.13340055516716
    rise: 0.3109952909604791
    off_axis_deg: 9.3780497801896
    tremor: 0.012462682069141681
  - kind: pull
    direction: back
    magnitude: 4.299137744030934
    onset: 5.070602649450165
    duration: 1.8567755408465418
    rise: 0.578003501983001
    off_axis_deg: 7.8804678676841045
    tremor: 0.06198964070829318
  label: sequence
  faults: []
- name: sphere-sequence-up-twist
  object:
    shape: sphere
    mass: 0.16103393465416327
    friction: 0.9824692517443767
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
    magnitude: 1.8941278933258219
    onset: 0.5
    duration: 1.7850015095281748
    rise: 0.6297714679821327
    off_axis_deg: 8.419970013306159
    tremor: 0.03240405859718347
  - kind: torque
    axis: -roll
    magnitude: 0.011149351445567715
    onset: 3.0850015095281744
    duration: 1.4407039255167298
    rise: 0.2906327643386793
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.4159713904468503
    onset: 5.325705435044904
    duration: 1.5769573600177476
    rise: 0.33673781106558054
    off_axis_deg: 9.704727573098367
    tremor: 0.0017285407217954064
  label: sequence
  faults: []
- name: sphere-sequence-up-bump
  object:
    shape: sphere
    mass: 0.3385235796737488
    friction: 0.9527610175691344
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
    magnitude: 1.2939319278363195
    onset: 0.5
    duration: 1.5278542072055
    rise: 0.5173887413033726
    off_axis_deg: 11.454918416445532
    tremor: 0.07493217609797899
  - kind: impulse
    direction: back
    magnitude: 4.245003495019267
    onset: 2.8278542072055
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.093867839164263
    onset: 3.6478542072055005
    duration: 1.4320173348437444
    rise: 0.45623576247153197
    off_axis_deg: 13.373600272173423
    tremor: 0.009675090906750094
  label: sequence
  faults: []
- name: sphere-sequence-down-front
  object:
    shape: sphere
    mass: 0.4553648182831804
    friction: 0.5456205497941276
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
    magnitude: 4.312367869403124
    onset: 0.5
    duration: 1.5903412744538878
    rise: 0.22422165720661336
    off_axis_deg: 6.343342685544342
    tremor: 0.07340233331607393
  - kind: pull
    direction: front
    magnitude: 2.155762484445882
    onset: 2.8903412744538874
    duration: 1.5883171593908108
    rise: 0.5494393988988575
    off_axis_deg: 9.43769812783864
    tremor: 0.011052745292967252
  - kind: pull
    direction: back
    magnitude: 2.714007665402871
    onset: 5.278658433844698
    duration: 1.7008873811478264
    rise: 0.7601483951913142
    off_axis_deg: 3.8164181790708684
    tremor: 0.03216690406317257
  label: sequence
  faults: []
- name: sphere-sequence-down-up
  object:
    shape: sphere
    mass: 0.4149868240592946
    friction: 0.6997486447619857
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
    magnitude: 1.0679128439276697
    onset: 0.5
    duration: 1.0823033554385226
    rise: 0.24449372639084588
    off_axis_deg: 0.41144956840174496
    tremor: 0.06865931990580906
  - kind: pull
    direction: up
    magnitude: 3.4540148497915775
    onset: 2.3823033554385225
    duration: 1.5486062006738837
    rise: 0.283913225112558
    off_axis_deg: 15.33503202904196
    tremor: 0.06400226360947749
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.730909556112406
    duration: 1.438515029125626
    rise: 0.5572884363323775
    off_axis_deg: 19.993829747830056
    tremor: 0.06625235429517473
  label: sequence
  faults: []
- name: sphere-sequence-down-twist
  object:
    shape: sphere
    mass: 0.37475396141294826
    friction: 0.8296338397834261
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
    magnitude: 2.3259965015272996
    onset: 0.5
    duration: 1.8719669546891018
    rise: 0.6569552850005715
    off_axis_deg: 2.7468457311634253
    tremor: 0.012399550536397328
  - kind: torque
    axis: pitch
    magnitude: 0.019832563019236943
    onset: 3.1719669546891014
    duration: 1.0272592922484431
    rise: 0.21828298118520464
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.8292867493554765
    onset: 4.999226246937544
    duration: 1.680654991873649
    rise: 0.4785792945389508
    off_axis_deg: 13.949265800095077
    tremor: 0.0007106360448692151
  label: sequence
  faults: []
- name: sphere-sequence-down-bump
  object:
    shape: sphere
    mass: 0.344294992689235
    friction: 1.1857369311463293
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
    magnitude: 3.5762601636524165
    onset: 0.5
    duration: 1.3137539725536964
    rise: 0.5078644943159303
    off_axis_deg: 15.850400678925007
    tremor: 0.003488023433108598
  - kind: impulse
    direction: left
    magnitude: 8.233493186925697
    onset: 2.6137539725536962
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.4337539725536965
    duration: 1.6964622224538717
    rise: 0.2874726670655076
    off_axis_deg: 14.170789753409219
    tremor: 0.047981421925701415
  label: sequence
  faults: []
- name: sphere-sequence-twist-front
  object:
    shape: sphere
    mass: 0.4799554982153018
    friction: 1.457742176376975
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
    magnitude: 0.021562293159359626
    onset: 0.5
    duration: 1.601184902404725
    rise: 0.4128301323227035
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.900002392630471
    onset: 2.901184902404725
    duration: 1.6481903785318202
    rise: 0.7356245096283391
    off_axis_deg: 13.425362008972748
    tremor: 0.0325635775005447
  - kind: pull
    direction: back
    magnitude: 3.3647215932786065
    onset: 5.3493752809365445
    duration: 1.0517346096578586
    rise: 0.24976150900181643
    off_axis_deg: 19.223804653843466
    tremor: 0.030520195466923576
  label: sequence
  faults: []
- name: sphere-sequence-twist-up
  object:
    shape: sphere
    mass: 0.22357144211904068
    friction: 0.5678928500233567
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
    magnitude: 0.024726996978096633
    onset: 0.5
    duration: 1.5010174663270277
    rise: 0.5699665149653028
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.452879512254262
    onset: 2.8010174663270275
    duration: 1.807010923190061
    rise: 0.7252119056392154
    off_axis_deg: 13.933014778644637
    tremor: 0.030212721091594067
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.408028389517089
    duration: 1.795981798707163
    rise: 0.32157097361311976
    off_axis_deg: 14.837123880418615
    tremor: 0.061769588746212474
  label: sequence
  faults: []
- name: sphere-sequence-twist-down
  object:
    shape: sphere
    mass: 0.21128991095856614
    friction: 0.8243812023798841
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
    magnitude: 0.035976526413323974
    onset: 0.5
    duration: 1.068382874910622
    rise: 0.21680981651329945
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.8677839305210413
    onset: 2.3683828749106217
    duration: 1.0391151191788823
    rise: 0.22095344591914226
    off_axis_deg: 9.184200916755236
    tremor: 0.008866527341070221
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.207497994089504
    duration: 2.02986359275979
    rise: 0.6430287440677575
    off_axis_deg: 11.736326445550997
    tremor: 0.021281820797007224
  label: sequence
  faults: []
- name: sphere-sequence-twist-bump
  object:
    shape: sphere
    mass: 0.3728335280124247
    friction: 1.053674351572003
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
    magnitude: 0.02160687106225573
    onset: 0.5
    duration: 1.2162025701478467
    rise: 0.5749728197258959
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: left
    magnitude: 9.683011565041568
    onset: 2.516202570147847
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.52545624961126
    onset: 3.3362025701478473
    duration: 1.364383727945203
    rise: 0.3428831653001342
    off_axis_deg: 7.110937927670216
    tremor: 0.07572596441064242
  label: sequence
  faults: []
- name: sphere-sequence-bump-front
  object:
    shape: sphere
    mass: 0.3034867662759704
    friction: 1.299468352878875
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
    magnitude: 8.513432998248014
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.9380721770837197
    onset: 1.32
    duration: 1.37465358236246
    rise: 0.5284521428701485
    off_axis_deg: 12.610838809779905
    tremor: 0.06999128223889389
  - kind: pull
    direction: back
    magnitude: 3.5749150726785066
    onset: 3.49465358236246
    duration: 1.2498100571304671
    rise: 0.22953903549538623
    off_axis_deg: 9.378526196128647
    tremor: 0.04293800679051952
  label: sequence
  faults: []
- name: sphere-sequence-bump-up
  object:
    shape: sphere
    mass: 0.4578428841526485
    friction: 1.1793806765174202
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
    magnitude: 7.386555756349056
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.7108501478580114
    onset: 1.32
    duration: 1.6760073497722323
    rise: 0.5430236385988961
    off_axis_deg: 4.246509395183031
    tremor: 0.05002341723372025
  - kind: pull
    direction: back
    magnitude: 3.9164019337647433
    onset: 3.796007349772232
    duration: 1.6070736839577175
    rise: 0.23854046170309634
    off_axis_deg: 3.4414650829521776
    tremor: 0.009877038832910242
  label: sequence
  faults: []
- name: sphere-sequence-bump-down
  object:
    shape: sphere
    mass: 0.3576344491280218
    friction: 0.6639936708839176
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
    magnitude: 8.984653913817043
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.0884008128459657
    onset: 1.32
    duration: 1.4024357719646248
    rise: 0.3798366073701015
    off_axis_deg: 19.89792826280501
    tremor: 0.052771801492137095
  - kind: pull
    direction: back
    magnitude: 3.6594272763010274
    onset: 3.5224357719646244
    duration: 1.5906097774442547
    rise: 0.5686410113964435
    off_axis_deg: 16.414814832628053
    tremor: 0.02840856741763404
  label: sequence
  faults: []
- name: sphere-sequence-bump-twist
  object:
    shape: sphere
    mass: 0.1263757819085939
    friction: 0.6128213828462308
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
    magnitude: 3.4426749372619043
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: yaw
    magnitude: 0.036581983706318974
    onset: 1.32
    duration: 1.222387659150877
    rise: 0.2890661533210935
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.3423876591508774
    duration: 1.355428400683943
    rise: 0.4232782550652019
    off_axis_deg: 19.074558029267248
    tremor: 0.06916281940353919
  label: sequence
  faults: []
