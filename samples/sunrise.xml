<?xml version="1.0" encoding="utf-8"?>
<!-- Light rig written by lightrig 0.1.0 from samples/sunrise.exr (sha256 b97206217e29763d62d9a65ad2d7058460acfb4824659e7a59f5bde374f21937) -->
<scene version="3.0.0">
    <emitter type="directional" id="sunrise_light-000">
        <vector name="direction" x="-0.8009619108903687" y="-0.13761990157993004" z="-0.5826841168180058"/>
        <rgb name="irradiance" value="1.2231534093623349, 1.2553730512434778, 0.8753005048953493"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-001">
        <vector name="direction" x="-0.8038210913171568" y="-0.143694803075859" z="-0.5772551054106712"/>
        <rgb name="irradiance" value="1.1910882976564643, 1.1910882976564643, 0.9776700741524532"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-002">
        <vector name="direction" x="-0.8045221155170698" y="-0.13761990160772294" z="-0.5777585380809349"/>
        <rgb name="irradiance" value="1.1521508337726247, 1.1324610473850034, 1.1420076104820318"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-003">
        <vector name="direction" x="-0.8002639888863677" y="-0.14369480309464264" z="-0.5821763922174029"/>
        <rgb name="irradiance" value="1.211953221033703, 1.1708195291510932, 0.4211731151793049"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-004">
        <vector name="direction" x="-0.8023217907049129" y="-0.15582167392635543" z="-0.5761938476718146"/>
        <rgb name="irradiance" value="0.3493243772085688, 0.26749618096464467, 0.11061026196665265"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-005">
        <vector name="direction" x="-0.7937329824771859" y="-0.13763349621072302" z="-0.5924904836777413"/>
        <rgb name="irradiance" value="0.34846027526199946, 0.24538678861735966, 0.08732058829389733"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-006">
        <vector name="direction" x="-0.8073797539117843" y="-0.1232835052439538" z="-0.57700876103237"/>
        <rgb name="irradiance" value="0.2695807097625139, 0.1753296655317161, 0.05114540969603816"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-007">
        <vector name="direction" x="-0.868554211380752" y="-0.07927341906330455" z="-0.48921294639734736"/>
        <rgb name="irradiance" value="0.1328222978299466, 0.10957309230886562, 0.057288993081591896"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-008">
        <vector name="direction" x="-0.7301140381473841" y="-0.07407930549493047" z="-0.6792979815938723"/>
        <rgb name="irradiance" value="0.12746231662005889, 0.10643830479529338, 0.055739624857289095"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-009">
        <vector name="direction" x="-0.704610370980437" y="-0.21229294256060594" z="-0.6770937391866582"/>
        <rgb name="irradiance" value="0.09411627988201104, 0.10328015243328079, 0.07896087573568093"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-010">
        <vector name="direction" x="-0.8479310559278619" y="-0.24579296611605952" z="-0.4696794036371308"/>
        <rgb name="irradiance" value="0.09029114302954479, 0.09995000065438679, 0.07983235121756473"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-011">
        <vector name="direction" x="-0.6023033482866635" y="-0.09010508230375448" z="-0.7931656515417871"/>
        <rgb name="irradiance" value="0.10901972431131846, 0.0964160808237943, 0.05631692804934906"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-012">
        <vector name="direction" x="-0.8212678185462016" y="0.016667668972564196" z="-0.5702993591363963"/>
        <rgb name="irradiance" value="0.1348680173626465, 0.08957697814393205, 0.03281141048534222"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-013">
        <vector name="direction" x="-0.43262198152935316" y="-0.17162789490780625" z="-0.8850887451477004"/>
        <rgb name="irradiance" value="0.08364574070459631, 0.08702267477289276, 0.0690456617582218"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-014">
        <vector name="direction" x="-0.9158307547698968" y="-0.1808842625339913" z="-0.3585176595164247"/>
        <rgb name="irradiance" value="0.08383349515316181, 0.08572945943128557, 0.061994819794678864"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-015">
        <vector name="direction" x="-0.7432263907388507" y="-0.33538701379531205" z="-0.5789042089039984"/>
        <rgb name="irradiance" value="0.07101856494507387, 0.08490757418096466, 0.07741741555647452"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-016">
        <vector name="direction" x="-0.912260147575622" y="-0.3418504028437062" z="-0.2256539944714033"/>
        <rgb name="irradiance" value="0.06457077112279425, 0.0779512829699751, 0.07807236810068761"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-017">
        <vector name="direction" x="-0.8046182247993494" y="-0.4389698880099154" z="-0.3998686656157322"/>
        <rgb name="irradiance" value="0.06345299575614022, 0.07771747800740765, 0.07995583370489016"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-018">
        <vector name="direction" x="-0.2120458175362079" y="-0.1458535650925274" z="-0.966314290909123"/>
        <rgb name="irradiance" value="0.07246276722454505, 0.07614644067717793, 0.06486851593054636"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-019">
        <vector name="direction" x="-0.98541029658813" y="-0.16185706183835585" z="-0.05261975780206877"/>
        <rgb name="irradiance" value="0.06941418839265334, 0.0715975246959442, 0.05783691815620563"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-020">
        <vector name="direction" x="-0.6330157549296589" y="-0.5147595095188727" z="-0.5781986694646779"/>
        <rgb name="irradiance" value="0.054348314990433744, 0.0702884870823837, 0.07956209735320116"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-021">
        <vector name="direction" x="0.07005989749838293" y="-0.26270727485247514" z="-0.9623286852744761"/>
        <rgb name="irradiance" value="0.052430468649770925, 0.0694702824570748, 0.08529877959068285"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-022">
        <vector name="direction" x="-0.5701318355643521" y="-0.2501775766889135" z="-0.7825349003067438"/>
        <rgb name="irradiance" value="0.060280247689783156, 0.069278093409339, 0.0601678948482686"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-023">
        <vector name="direction" x="-0.9021400443280209" y="-0.2454167450795091" z="0.3548435735002339"/>
        <rgb name="irradiance" value="0.05136448575835565, 0.06753174353501415, 0.08115558899898882"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-024">
        <vector name="direction" x="-0.5525406226211546" y="-0.3893457532617962" z="-0.736959120148758"/>
        <rgb name="irradiance" value="0.055000031598124215, 0.06725825400524668, 0.06930314906254786"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-025">
        <vector name="direction" x="-0.9315725621644354" y="-0.3609555342831921" z="0.04340119460019833"/>
        <rgb name="irradiance" value="0.0477749189229368, 0.06364174569455121, 0.07590313145717814"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-026">
        <vector name="direction" x="-0.6430068763071937" y="-0.6797476604052011" z="-0.35282470887867345"/>
        <rgb name="irradiance" value="0.045731511505221534, 0.06230677752917737, 0.08344818437590244"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-027">
        <vector name="direction" x="-0.2616703631674567" y="-0.37909469247884486" z="-0.8875899025868766"/>
        <rgb name="irradiance" value="0.046200516244632714, 0.06179431634738664, 0.07509744708257651"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-028">
        <vector name="direction" x="-0.8066531422422987" y="-0.575172951307603" z="-0.13596611414145576"/>
        <rgb name="irradiance" value="0.045036553237835134, 0.06017929573304284, 0.07779884703879127"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-029">
        <vector name="direction" x="-0.7363703803629447" y="0.16760969789088223" z="-0.6554888649680168"/>
        <rgb name="irradiance" value="0.08291782864267114, 0.05505741008736312, 0.016451570807823612"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-030">
        <vector name="direction" x="0.9710367993105763" y="-0.1756164998955041" z="-0.16200734350369525"/>
        <rgb name="irradiance" value="0.044635186374393836, 0.05942936583722308, 0.08080917947920961"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-031">
        <vector name="direction" x="0.11988568008432086" y="-0.1437331903904823" z="0.982327946100941"/>
        <rgb name="irradiance" value="0.04807850158678357, 0.05902932410239236, 0.07337255083451023"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-032">
        <vector name="direction" x="-0.7667169417434049" y="-0.5987659173203349" z="0.23156966014393607"/>
        <rgb name="irradiance" value="0.037785501251458874, 0.058046268319791955, 0.09271278307728513"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-033">
        <vector name="direction" x="-0.29046363283312404" y="-0.33447977032405135" z="0.8965233746229676"/>
        <rgb name="irradiance" value="0.033593229758634796, 0.057647009073359144, 0.09862320880479612"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-034">
        <vector name="direction" x="-0.8983411295998622" y="0.3122058259920572" z="-0.3090481145159453"/>
        <rgb name="irradiance" value="0.07473205004831011, 0.053350722455051604, 0.014272410641988267"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-035">
        <vector name="direction" x="0.42385823281296725" y="-0.19700315753745115" z="-0.88404409075393"/>
        <rgb name="irradiance" value="0.04297407196662819, 0.056753167628055184, 0.07222387033292467"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-036">
        <vector name="direction" x="0.7671091228788537" y="-0.31962530314812837" z="0.5562223109364661"/>
        <rgb name="irradiance" value="0.03128430778003829, 0.057243307306664215, 0.09935480925254007"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-037">
        <vector name="direction" x="-0.3907142865843086" y="-0.5405667991813653" z="-0.7450703871995775"/>
        <rgb name="irradiance" value="0.04233974140205645, 0.05665169858423564, 0.07097416164952496"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-038">
        <vector name="direction" x="-0.6962743748624799" y="-0.26872087031547265" z="0.6655757573460422"/>
        <rgb name="irradiance" value="0.040970973591351025, 0.055356581475814695, 0.07683791923561112"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-039">
        <vector name="direction" x="-0.44497405791520056" y="-0.8942483056949012" z="-0.04814618930173119"/>
        <rgb name="irradiance" value="0.03384149513520231, 0.055201706605635524, 0.09800103160448452"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-040">
        <vector name="direction" x="0.47290730360575345" y="-0.31161653754334917" z="0.8241685602629053"/>
        <rgb name="irradiance" value="0.03148306863493593, 0.05591329361316407, 0.09554536411174336"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-041">
        <vector name="direction" x="0.7767333421516225" y="-0.29783255994827607" z="-0.5549604323054274"/>
        <rgb name="irradiance" value="0.03182544869400642, 0.05500384762389312, 0.09110210229610151"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-042">
        <vector name="direction" x="-0.011588144883736091" y="-0.612999277440004" z="-0.7899984814897979"/>
        <rgb name="irradiance" value="0.03453868205399127, 0.05323626022837051, 0.0861240291930878"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-043">
        <vector name="direction" x="-0.33928388449218866" y="-0.7732564951039849" z="-0.5356872581118506"/>
        <rgb name="irradiance" value="0.03654380102523578, 0.05274072694482086, 0.08057705922008533"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-044">
        <vector name="direction" x="0.9486388662996397" y="-0.09311245210342042" z="0.3023480984048393"/>
        <rgb name="irradiance" value="0.048855117655446256, 0.0500955084936009, 0.0514458945896238"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-045">
        <vector name="direction" x="0.6931596885248744" y="0.06141530827994594" z="0.7181627991708971"/>
        <rgb name="irradiance" value="0.06169802093333519, 0.048608054033594854, 0.02162296586990919"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-046">
        <vector name="direction" x="0.4357089012057015" y="-0.5996022300824638" z="-0.6712934671887223"/>
        <rgb name="irradiance" value="0.025353431555097193, 0.05083062061261821, 0.10229602046655563"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-047">
        <vector name="direction" x="-0.4801392767969765" y="-0.6680230100429945" z="0.5685169592281077"/>
        <rgb name="irradiance" value="0.025011748196651022, 0.050520870937340694, 0.10413311546041924"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-048">
        <vector name="direction" x="0.8915406603533851" y="-0.4302755597608778" z="0.1414856657372521"/>
        <rgb name="irradiance" value="0.024147805747708657, 0.050728930326463806, 0.10045902818356811"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-049">
        <vector name="direction" x="0.1238800331280225" y="-0.5964439934106831" z="0.7930373888515705"/>
        <rgb name="irradiance" value="0.02125126270022483, 0.050108631248802035, 0.11243489156470886"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-050">
        <vector name="direction" x="-0.4302859527523644" y="0.16124238705736477" z="-0.8881750342584692"/>
        <rgb name="irradiance" value="0.06562896336053069, 0.04656938111936697, 0.01618493937497515"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-051">
        <vector name="direction" x="0.6841932845799489" y="-0.7064239100620845" z="-0.18123136767209216"/>
        <rgb name="irradiance" value="0.02002059443873504, 0.048629083359038566, 0.11317128509699918"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-052">
        <vector name="direction" x="0.5508304132341921" y="-0.726595129957833" z="0.41066455042748556"/>
        <rgb name="irradiance" value="0.019490017033078438, 0.048433270820271296, 0.11519712131219051"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-053">
        <vector name="direction" x="0.0786344607140836" y="-0.9409829403465694" z="-0.32919253874431914"/>
        <rgb name="irradiance" value="0.025739935268203003, 0.04819776710424636, 0.097510804606012"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-054">
        <vector name="direction" x="0.022217946116961342" y="-0.9500241920493403" z="0.3113846454007359"/>
        <rgb name="irradiance" value="0.02145705876346929, 0.045371843016389135, 0.10115044186439169"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-055">
        <vector name="direction" x="0.13083648943637766" y="0.20020598124213304" z="-0.9709785672747053"/>
        <rgb name="irradiance" value="0.051288800768503326, 0.03978013182204737, 0.014963172047038287"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-056">
        <vector name="direction" x="0.8040525763514743" y="0.11704280136037867" z="-0.582924040602437"/>
        <rgb name="irradiance" value="0.04708183302359771, 0.039468280938095054, 0.022124101791757698"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-057">
        <vector name="direction" x="-0.9147887728396519" y="0.33101562017426" z="0.23149548653737154"/>
        <rgb name="irradiance" value="0.0480367261015935, 0.03736711932971834, 0.009003234408016645"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-058">
        <vector name="direction" x="-0.324953737021265" y="0.9340745251387526" z="0.1480197631491438"/>
        <rgb name="irradiance" value="0.04288112357978451, 0.039320962539540046, 0.004741357763559601"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-059">
        <vector name="direction" x="-0.47984859686140924" y="0.2879034447439718" z="0.828768321423238"/>
        <rgb name="irradiance" value="0.04220660955352321, 0.03486650114217476, 0.011666106252276709"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-060">
        <vector name="direction" x="-0.3924554507770508" y="0.6375416322091286" z="-0.6629625829226728"/>
        <rgb name="irradiance" value="0.04178502602011924, 0.03449392978404013, 0.006390604318272683"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-061">
        <vector name="direction" x="0.2651471707795271" y="0.5283655189738649" z="0.8065524509832518"/>
        <rgb name="irradiance" value="0.041769575169621084, 0.034107543410332, 0.008582203800451245"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-062">
        <vector name="direction" x="0.8545842874348417" y="0.482099808417" z="0.19304266469818504"/>
        <rgb name="irradiance" value="0.0434186787382131, 0.03336879271217202, 0.008990932551972556"/>
    </emitter>
    <emitter type="directional" id="sunrise_light-063">
        <vector name="direction" x="0.3694695898526988" y="0.7714646284926577" z="-0.5180101824855992"/>
        <rgb name="irradiance" value="0.034867165694024656, 0.0357229235303003, 0.00595214761519918"/>
    </emitter>
</scene>
