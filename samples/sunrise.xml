<?xml version="1.0" encoding="utf-8"?>
<!-- Light rig written by lightrig 0.1.0 from samples/sunrise.exr (sha256 b97206217e29763d62d9a65ad2d7058460acfb4824659e7a59f5bde374f21937) -->
<scene version="3.0.0">
    <emitter type="directional" id="light-000">
        <vector name="direction" x="-0.801066146812821" y="-0.13756460310589555" z="-0.5825538673829033"/>
        <rgb name="irradiance" value="1.2390527198582517, 1.2660752317438444, 0.8783539397593623"/>
    </emitter>
    <emitter type="directional" id="light-001">
        <vector name="direction" x="-0.8048667685472718" y="-0.1376752418502817" z="-0.5772651147174397"/>
        <rgb name="irradiance" value="1.2486938185577867, 1.1859837709939416, 1.149612415148155"/>
    </emitter>
    <emitter type="directional" id="light-002">
        <vector name="direction" x="-0.8038210913171568" y="-0.143694803075859" z="-0.5772551054106712"/>
        <rgb name="irradiance" value="1.1910882976564643, 1.1910882976564643, 0.9776700741524532"/>
    </emitter>
    <emitter type="directional" id="light-003">
        <vector name="direction" x="-0.8002639888723383" y="-0.143694803075859" z="-0.5821763922413242"/>
        <rgb name="irradiance" value="1.2119532077755715, 1.1708195278264744, 0.4211731142614074"/>
    </emitter>
    <emitter type="directional" id="light-004">
        <vector name="direction" x="-0.7934464752847027" y="-0.137562220692042" z="-0.5928906529003098"/>
        <rgb name="irradiance" value="0.25531213029604594, 0.18948050972731745, 0.07527578001467569"/>
    </emitter>
    <emitter type="directional" id="light-005">
        <vector name="direction" x="-0.8026235821626468" y="-0.15654557161518873" z="-0.5755769882162376"/>
        <rgb name="irradiance" value="0.2398249858333597, 0.17480582430009378, 0.05847054108895296"/>
    </emitter>
    <emitter type="directional" id="light-006">
        <vector name="direction" x="-0.8069307954483087" y="-0.11580856841667643" z="-0.5791813764602932"/>
        <rgb name="irradiance" value="0.18599774148305476, 0.13700952790372872, 0.056473648106089035"/>
    </emitter>
    <emitter type="directional" id="light-007">
        <vector name="direction" x="-0.7944373928252848" y="-0.15201817678967453" z="-0.5880133525750135"/>
        <rgb name="irradiance" value="0.17960923999766265, 0.12829773988089557, 0.05165237582014092"/>
    </emitter>
    <emitter type="directional" id="light-008">
        <vector name="direction" x="-0.8425101568222014" y="-0.0039538453157314515" z="-0.5386659472796185"/>
        <rgb name="irradiance" value="0.1431379122611139, 0.10033074549119303, 0.04014772469614097"/>
    </emitter>
    <emitter type="directional" id="light-009">
        <vector name="direction" x="-0.7056200862733496" y="-0.14515421465964895" z="-0.6935636580834749"/>
        <rgb name="irradiance" value="0.10535911675139785, 0.10585649793469283, 0.07039894954133967"/>
    </emitter>
    <emitter type="directional" id="light-010">
        <vector name="direction" x="-0.8702407776750325" y="-0.13168170707125265" z="-0.4747008709643954"/>
        <rgb name="irradiance" value="0.10983419214103719, 0.10314139422955591, 0.06429667828716291"/>
    </emitter>
    <emitter type="directional" id="light-011">
        <vector name="direction" x="-0.5926364521745815" y="-0.09961124026958015" z="-0.7992869549579055"/>
        <rgb name="irradiance" value="0.11065602908726241, 0.0991629681160931, 0.059227030875803596"/>
    </emitter>
    <emitter type="directional" id="light-012">
        <vector name="direction" x="-0.7158052507224071" y="-0.3100928888917131" z="-0.6256718335493644"/>
        <rgb name="irradiance" value="0.08425006011205531, 0.0993955857589025, 0.08805734615024961"/>
    </emitter>
    <emitter type="directional" id="light-013">
        <vector name="direction" x="-0.8197937790988864" y="-0.28843692309538915" z="-0.49471436318953876"/>
        <rgb name="irradiance" value="0.08368730792814602, 0.09653574249097227, 0.08202014315569356"/>
    </emitter>
    <emitter type="directional" id="light-014">
        <vector name="direction" x="-0.7559063463870505" y="-0.012415858835039727" z="-0.6545620229903113"/>
        <rgb name="irradiance" value="0.12569257782801896, 0.08855373687943734, 0.036020429276319814"/>
    </emitter>
    <emitter type="directional" id="light-015">
        <vector name="direction" x="-0.44022293728599265" y="-0.20925594148590823" z="-0.8731641978689569"/>
        <rgb name="irradiance" value="0.08567518952202353, 0.09426555918158785, 0.0806315040612028"/>
    </emitter>
    <emitter type="directional" id="light-016">
        <vector name="direction" x="-0.9098874677970992" y="-0.222452920400851" z="-0.3501706643208639"/>
        <rgb name="irradiance" value="0.08418161252592553, 0.09231983079449292, 0.07333774208533074"/>
    </emitter>
    <emitter type="directional" id="light-017">
        <vector name="direction" x="-0.5982991123978643" y="-0.2843110505720724" z="-0.7491364352549758"/>
        <rgb name="irradiance" value="0.07403068130673424, 0.08641039364707889, 0.07749759072084461"/>
    </emitter>
    <emitter type="directional" id="light-018">
        <vector name="direction" x="-0.978413934098114" y="-0.20254415097445735" z="-0.04101268667970498"/>
        <rgb name="irradiance" value="0.07113251738282568, 0.07982488103649818, 0.07111033116670419"/>
    </emitter>
    <emitter type="directional" id="light-019">
        <vector name="direction" x="-0.7896722820297353" y="-0.46493475930947986" z="-0.40031657045366786"/>
        <rgb name="irradiance" value="0.06458479456056468, 0.08000715736017824, 0.08456216087224604"/>
    </emitter>
    <emitter type="directional" id="light-020">
        <vector name="direction" x="-0.4652439395187764" y="-0.47645598032070763" z="-0.7460145947350378"/>
        <rgb name="irradiance" value="0.06054300439267045, 0.0780583438039277, 0.0901302286072977"/>
    </emitter>
    <emitter type="directional" id="light-021">
        <vector name="direction" x="-0.6341383030320447" y="-0.5359987522297069" z="-0.5572916204608105"/>
        <rgb name="irradiance" value="0.05744032136866315, 0.07490660601648547, 0.08645595972917625"/>
    </emitter>
    <emitter type="directional" id="light-022">
        <vector name="direction" x="-0.90070089816912" y="-0.37169919798764267" z="-0.22489463811457117"/>
        <rgb name="irradiance" value="0.060793057705152045, 0.07416333947515391, 0.07650191438020629"/>
    </emitter>
    <emitter type="directional" id="light-023">
        <vector name="direction" x="-0.2074552385787705" y="-0.1668159872113795" z="-0.9639163606853649"/>
        <rgb name="irradiance" value="0.06470694650963034, 0.07128537342764607, 0.06313241467265646"/>
    </emitter>
    <emitter type="directional" id="light-024">
        <vector name="direction" x="-0.9151338802370458" y="-0.26869334863516003" z="0.30055592764328"/>
        <rgb name="irradiance" value="0.052922453520424025, 0.06971035238205053, 0.08406164475970301"/>
    </emitter>
    <emitter type="directional" id="light-025">
        <vector name="direction" x="0.08446502881429394" y="-0.2800018811413989" z="-0.956276427328771"/>
        <rgb name="irradiance" value="0.05070425438907433, 0.06906123092827647, 0.08786154861154473"/>
    </emitter>
    <emitter type="directional" id="light-026">
        <vector name="direction" x="-0.7101711924223909" y="-0.6735223855932575" z="-0.20499871599141017"/>
        <rgb name="irradiance" value="0.049314481731988775, 0.0676104186702646, 0.09299511727019946"/>
    </emitter>
    <emitter type="directional" id="light-027">
        <vector name="direction" x="-0.2403806837316721" y="-0.40305017653337377" z="-0.8830445527181002"/>
        <rgb name="irradiance" value="0.048732614027069875, 0.06613561537413397, 0.08296759464780283"/>
    </emitter>
    <emitter type="directional" id="light-028">
        <vector name="direction" x="-0.4048914249595069" y="-0.7561607370251056" z="-0.5140854732200757"/>
        <rgb name="irradiance" value="0.04582441023147339, 0.0651313345927012, 0.09615939858075488"/>
    </emitter>
    <emitter type="directional" id="light-029">
        <vector name="direction" x="-0.8943684399511975" y="-0.44712689092977176" z="0.013514326721578972"/>
        <rgb name="irradiance" value="0.04647501704776478, 0.0633715194194381, 0.0806186783940416"/>
    </emitter>
    <emitter type="directional" id="light-030">
        <vector name="direction" x="-0.7403021089402444" y="-0.24775730157444215" z="0.6249552840125265"/>
        <rgb name="irradiance" value="0.045701134746967215, 0.061134965551523264, 0.08157433926747154"/>
    </emitter>
    <emitter type="directional" id="light-031">
        <vector name="direction" x="-0.7130594022322033" y="0.1946529179003957" z="-0.6735402960782041"/>
        <rgb name="irradiance" value="0.08251974834717399, 0.05534643758888554, 0.015882338592688786"/>
    </emitter>
    <emitter type="directional" id="light-032">
        <vector name="direction" x="0.9632337442934044" y="-0.15048510800389564" z="-0.22256456619049755"/>
        <rgb name="irradiance" value="0.047531767033982354, 0.05903451264698824, 0.07547724941710711"/>
    </emitter>
    <emitter type="directional" id="light-033">
        <vector name="direction" x="0.7376524099234776" y="-0.3543617222959832" z="0.5747144437940551"/>
        <rgb name="irradiance" value="0.03144664454874822, 0.05948539251187832, 0.1073734143185783"/>
    </emitter>
    <emitter type="directional" id="light-034">
        <vector name="direction" x="-0.04941328904768613" y="-0.6619533216215173" z="-0.7479145184175328"/>
        <rgb name="irradiance" value="0.03735423095287851, 0.05741710145055402, 0.09375951580786542"/>
    </emitter>
    <emitter type="directional" id="light-035">
        <vector name="direction" x="-0.27291692382739763" y="-0.3051343015841984" z="0.9123647355555309"/>
        <rgb name="irradiance" value="0.035348068791987264, 0.05745134510292919, 0.09455028720109301"/>
    </emitter>
    <emitter type="directional" id="light-036">
        <vector name="direction" x="0.735444570932239" y="-0.28820350707900677" z="-0.6132373289303706"/>
        <rgb name="irradiance" value="0.0339184264935615, 0.05652302224508785, 0.09112791202139443"/>
    </emitter>
    <emitter type="directional" id="light-037">
        <vector name="direction" x="0.4425951803852064" y="-0.2948453739287191" z="0.8468622743826888"/>
        <rgb name="irradiance" value="0.03277013971660374, 0.05651425219071242, 0.09409268889537464"/>
    </emitter>
    <emitter type="directional" id="light-038">
        <vector name="direction" x="-0.41261694239109364" y="0.07811010251437996" z="-0.9075494866601039"/>
        <rgb name="irradiance" value="0.07131605012399218, 0.05164102834036156, 0.022595989988713195"/>
    </emitter>
    <emitter type="directional" id="light-039">
        <vector name="direction" x="0.9398268849752467" y="-0.13994957046015727" z="0.3116721739355979"/>
        <rgb name="irradiance" value="0.04627496486988652, 0.05470259785102356, 0.06586084526291104"/>
    </emitter>
    <emitter type="directional" id="light-040">
        <vector name="direction" x="-0.737760250536892" y="-0.6336522890030875" z="0.2327973139211243"/>
        <rgb name="irradiance" value="0.03454355132522484, 0.05404947758298126, 0.08877537124559"/>
    </emitter>
    <emitter type="directional" id="light-041">
        <vector name="direction" x="0.910768962650962" y="-0.40281801032782233" z="0.09076093447747796"/>
        <rgb name="irradiance" value="0.02650652118156731, 0.05402988298623149, 0.10403287270083193"/>
    </emitter>
    <emitter type="directional" id="light-042">
        <vector name="direction" x="0.12465276270396401" y="-0.1271764741959769" z="0.984016175253918"/>
        <rgb name="irradiance" value="0.044970012204857295, 0.05243554281561909, 0.06176804592232588"/>
    </emitter>
    <emitter type="directional" id="light-043">
        <vector name="direction" x="-0.4069897471041645" y="-0.9127591044117543" z="-0.03507368052457683"/>
        <rgb name="irradiance" value="0.0316320693369444, 0.05281990346447815, 0.0959020137734304"/>
    </emitter>
    <emitter type="directional" id="light-044">
        <vector name="direction" x="0.4203141146162143" y="-0.16794880402480158" z="-0.8917001986548094"/>
        <rgb name="irradiance" value="0.042477370723348985, 0.05275381035064796, 0.06317058161545162"/>
    </emitter>
    <emitter type="directional" id="light-045">
        <vector name="direction" x="-0.49804514687629975" y="-0.6099188620273369" z="0.6164008544901958"/>
        <rgb name="irradiance" value="0.02661646153414529, 0.05291432800023774, 0.10665195399072495"/>
    </emitter>
    <emitter type="directional" id="light-046">
        <vector name="direction" x="-0.9525534309475348" y="0.06995201192977031" z="-0.2962240321396249"/>
        <rgb name="irradiance" value="0.0691558226766317, 0.04706058694957791, 0.017754743696648548"/>
    </emitter>
    <emitter type="directional" id="light-047">
        <vector name="direction" x="0.40610236199210603" y="-0.6079839895499344" z="-0.6822289498660826"/>
        <rgb name="irradiance" value="0.025844538061082934, 0.051107622504896366, 0.10210624363310707"/>
    </emitter>
    <emitter type="directional" id="light-048">
        <vector name="direction" x="0.11973687514331274" y="-0.5906689488828767" z="0.7979807476101867"/>
        <rgb name="irradiance" value="0.021205120763516737, 0.04992442663061843, 0.11157812541912307"/>
    </emitter>
    <emitter type="directional" id="light-049">
        <vector name="direction" x="0.5516832547722604" y="-0.749069417753219" z="0.3667977559783302"/>
        <rgb name="irradiance" value="0.01981301426646991, 0.049547171682649084, 0.11873153599311445"/>
    </emitter>
    <emitter type="directional" id="light-050">
        <vector name="direction" x="0.7091923168065454" y="0.03701368986596226" z="0.7040427860187696"/>
        <rgb name="irradiance" value="0.05902387925568762, 0.04723483801291752, 0.023484062793120725"/>
    </emitter>
    <emitter type="directional" id="light-051">
        <vector name="direction" x="0.7021104102265059" y="-0.6804926587082639" z="-0.2096919485715315"/>
        <rgb name="irradiance" value="0.020464725711306926, 0.04939678862152304, 0.11373910955788952"/>
    </emitter>
    <emitter type="directional" id="light-052">
        <vector name="direction" x="0.08475748826740218" y="-0.9539891018655686" z="-0.28761252007575533"/>
        <rgb name="irradiance" value="0.025391559144467807, 0.04777949252078036, 0.09714564344868984"/>
    </emitter>
    <emitter type="directional" id="light-053">
        <vector name="direction" x="0.06502637114020884" y="0.1792637661639737" z="-0.9816496692797507"/>
        <rgb name="irradiance" value="0.05442670823587743, 0.04265730128682118, 0.017191655514871142"/>
    </emitter>
    <emitter type="directional" id="light-054">
        <vector name="direction" x="0.011262642326758936" y="-0.9269699971953608" z="0.374966368075128"/>
        <rgb name="irradiance" value="0.02032288201456233, 0.04394049430929776, 0.09945101061893596"/>
    </emitter>
    <emitter type="directional" id="light-055">
        <vector name="direction" x="-0.898096954397323" y="0.3027028731645676" z="0.31904988807421436"/>
        <rgb name="irradiance" value="0.04831373799192618, 0.03760649235461976, 0.010200743777221298"/>
    </emitter>
    <emitter type="directional" id="light-056">
        <vector name="direction" x="0.8824486020785286" y="0.42372932741739383" z="0.20429860933460522"/>
        <rgb name="irradiance" value="0.04864649084493687, 0.03679623307708277, 0.009771976789977216"/>
    </emitter>
    <emitter type="directional" id="light-057">
        <vector name="direction" x="0.7641642649854731" y="0.20629829574610398" z="-0.6111415460361574"/>
        <rgb name="irradiance" value="0.044003809751347656, 0.03641764732055284, 0.01540061435928072"/>
    </emitter>
    <emitter type="directional" id="light-058">
        <vector name="direction" x="-0.8449911426757648" y="0.47060199351342585" z="-0.25401522100199925"/>
        <rgb name="irradiance" value="0.046498304659150724, 0.03578521134914703, 0.007186228445130629"/>
    </emitter>
    <emitter type="directional" id="light-059">
        <vector name="direction" x="-0.38501348269233543" y="0.3378053459488198" z="0.8588667919960096"/>
        <rgb name="irradiance" value="0.04160140510904189, 0.03458303721174228, 0.010242626907118076"/>
    </emitter>
    <emitter type="directional" id="light-060">
        <vector name="direction" x="-0.3041717183924757" y="0.9452269350504113" z="0.1184297554898012"/>
        <rgb name="irradiance" value="0.0387394900079934, 0.0353961328427507, 0.004232973807229427"/>
    </emitter>
    <emitter type="directional" id="light-061">
        <vector name="direction" x="-0.37340417551192284" y="0.632119277056865" z="-0.678965788006559"/>
        <rgb name="irradiance" value="0.041334702473823905, 0.03433876362082501, 0.006413510110735326"/>
    </emitter>
    <emitter type="directional" id="light-062">
        <vector name="direction" x="0.32486651102093334" y="0.5476351909966549" z="0.7710755135517813"/>
        <rgb name="irradiance" value="0.040587339296210244, 0.033167276960568225, 0.008336311739736082"/>
    </emitter>
    <emitter type="directional" id="light-063">
        <vector name="direction" x="0.331487712831624" y="0.7983086177309674" z="-0.5028113434461587"/>
        <rgb name="irradiance" value="0.03287847125183472, 0.033469261424133846, 0.0056702648548631"/>
    </emitter>
</scene>
