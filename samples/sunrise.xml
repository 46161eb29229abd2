<?xml version="1.0" encoding="utf-8"?>
<!-- Light rig written by lightrig 0.1.0 from samples/sunrise.exr (sha256 b97206217e29763d62d9a65ad2d7058460acfb4824659e7a59f5bde374f21937) -->
<scene version="3.0.0">
    <emitter type="directional" id="light-000">
        <vector name="direction" x="-0.8009619108706921" y="-0.13761990160772308" z="-0.5826841168384891"/>
        <rgb name="irradiance" value="1.223153396806774, 1.255373047259245, 0.8753005048256645"/>
    </emitter>
    <emitter type="directional" id="light-001">
        <vector name="direction" x="-0.8038210913171568" y="-0.143694803075859" z="-0.5772551054106712"/>
        <rgb name="irradiance" value="1.1910882976564643, 1.1910882976564643, 0.9776700741524532"/>
    </emitter>
    <emitter type="directional" id="light-002">
        <vector name="direction" x="-0.8045221155204388" y="-0.13761990157787105" z="-0.5777585380833543"/>
        <rgb name="irradiance" value="1.1521508463281855, 1.1324610513692361, 1.1420076114185824"/>
    </emitter>
    <emitter type="directional" id="light-003">
        <vector name="direction" x="-0.8002639888757909" y="-0.1436948030848135" z="-0.582176392234368"/>
        <rgb name="irradiance" value="1.2119532165673086, 1.1708195278486722, 0.42117311431243926"/>
    </emitter>
    <emitter type="directional" id="light-004">
        <vector name="direction" x="-0.802309745587524" y="-0.15583610203237278" z="-0.5762067176271365"/>
        <rgb name="irradiance" value="0.3885177680485481, 0.27854327588221645, 0.0977327690894677"/>
    </emitter>
    <emitter type="directional" id="light-005">
        <vector name="direction" x="-0.7937277731809788" y="-0.13761659141910357" z="-0.5925013888990917"/>
        <rgb name="irradiance" value="0.30468811697657566, 0.22970446450695733, 0.09642166832055038"/>
    </emitter>
    <emitter type="directional" id="light-006">
        <vector name="direction" x="-0.8071145801951156" y="-0.12375452701089837" z="-0.5772788507132158"/>
        <rgb name="irradiance" value="0.2694326493311923, 0.1772106569925393, 0.05430028962332722"/>
    </emitter>
    <emitter type="directional" id="light-007">
        <vector name="direction" x="-0.8217934690015392" y="-0.27951119303848976" z="-0.4965168549733398"/>
        <rgb name="irradiance" value="0.09179615134217348, 0.10497578076220074, 0.08793408041570046"/>
    </emitter>
    <emitter type="directional" id="light-008">
        <vector name="direction" x="-0.7725290986060382" y="-0.013993351642872928" z="-0.6348251553906327"/>
        <rgb name="irradiance" value="0.13427945191028837, 0.09454311616751537, 0.038265819139978376"/>
    </emitter>
    <emitter type="directional" id="light-009">
        <vector name="direction" x="-0.8512068964325198" y="-0.0023053072725305753" z="-0.5248252137846435"/>
        <rgb name="irradiance" value="0.13379776805403426, 0.09371051990011513, 0.037591410399691126"/>
    </emitter>
    <emitter type="directional" id="light-010">
        <vector name="direction" x="-0.7031731856746658" y="-0.12425767944063656" z="-0.7000767815376896"/>
        <rgb name="irradiance" value="0.1027727235858385, 0.09941025357731444, 0.06257791326815433"/>
    </emitter>
    <emitter type="directional" id="light-011">
        <vector name="direction" x="-0.8719959839212164" y="-0.12605967726933023" z="-0.4730031308480127"/>
        <rgb name="irradiance" value="0.10557449761363893, 0.09758059473721681, 0.05967051480498132"/>
    </emitter>
    <emitter type="directional" id="light-012">
        <vector name="direction" x="-0.5933252567476639" y="-0.10034802507447114" z="-0.7986835503307754"/>
        <rgb name="irradiance" value="0.10551940539201525, 0.09477913948290491, 0.0569310452549362"/>
    </emitter>
    <emitter type="directional" id="light-013">
        <vector name="direction" x="-0.7154306927874765" y="-0.2522782468902246" z="-0.651547857001791"/>
        <rgb name="irradiance" value="0.07910629556707459, 0.09059012023639938, 0.07387640009690183"/>
    </emitter>
    <emitter type="directional" id="light-014">
        <vector name="direction" x="-0.5683787719735749" y="-0.2883597212225709" z="-0.7705804583210323"/>
        <rgb name="irradiance" value="0.07602949532181785, 0.08886290126366525, 0.08120516901980146"/>
    </emitter>
    <emitter type="directional" id="light-015">
        <vector name="direction" x="-0.9163043257815073" y="-0.19605480007771495" z="-0.3492118238556427"/>
        <rgb name="irradiance" value="0.08296672999151233, 0.08524662209230262, 0.06328342871060808"/>
    </emitter>
    <emitter type="directional" id="light-016">
        <vector name="direction" x="-0.9093846239279586" y="-0.3447238168686713" z="-0.23277692292600685"/>
        <rgb name="irradiance" value="0.07018392605216103, 0.08412510139052949, 0.0837841425621653"/>
    </emitter>
    <emitter type="directional" id="light-017">
        <vector name="direction" x="-0.4289000311824382" y="-0.18897487403956495" z="-0.883364737938658"/>
        <rgb name="irradiance" value="0.07637295011795235, 0.08208905794283863, 0.06781032280626269"/>
    </emitter>
    <emitter type="directional" id="light-018">
        <vector name="direction" x="-0.9816233659446324" y="-0.18815808563398936" z="-0.03181355437675069"/>
        <rgb name="irradiance" value="0.07221390114231249, 0.07879668231418552, 0.06860031471573964"/>
    </emitter>
    <emitter type="directional" id="light-019">
        <vector name="direction" x="-0.6776380011490909" y="-0.41283368428417994" z="-0.6085844957925026"/>
        <rgb name="irradiance" value="0.06436023344643423, 0.07929102669129597, 0.08030252930443367"/>
    </emitter>
    <emitter type="directional" id="light-020">
        <vector name="direction" x="-0.796881667628786" y="-0.456771819101534" z="-0.3953974115644161"/>
        <rgb name="irradiance" value="0.06397995476043955, 0.07898721537248939, 0.08289069347465178"/>
    </emitter>
    <emitter type="directional" id="light-021">
        <vector name="direction" x="-0.21189340212508984" y="-0.15980825947324223" z="-0.9641382195204109"/>
        <rgb name="irradiance" value="0.06640422763741942, 0.07166588731478579, 0.06255059522475055"/>
    </emitter>
    <emitter type="directional" id="light-022">
        <vector name="direction" x="-0.25773291744803667" y="-0.4011829522142903" z="-0.8789914573625558"/>
        <rgb name="irradiance" value="0.052306510363149566, 0.07041034859939514, 0.08719853845642256"/>
    </emitter>
    <emitter type="directional" id="light-023">
        <vector name="direction" x="-0.4542912073021767" y="-0.49267793021904244" z="-0.7422182671175718"/>
        <rgb name="irradiance" value="0.05317785411162643, 0.06913459331622059, 0.0812243228538429"/>
    </emitter>
    <emitter type="directional" id="light-024">
        <vector name="direction" x="0.06987888976143763" y="-0.271227135900634" z="-0.9599754067250099"/>
        <rgb name="irradiance" value="0.05026430087029952, 0.06788901585431889, 0.08482756892002431"/>
    </emitter>
    <emitter type="directional" id="light-025">
        <vector name="direction" x="-0.6058098802026588" y="-0.6090026610495577" z="-0.5119669402250479"/>
        <rgb name="irradiance" value="0.0493298334671939, 0.06612746223735477, 0.08218491334949715"/>
    </emitter>
    <emitter type="directional" id="light-026">
        <vector name="direction" x="-0.9033609903976964" y="-0.4284681189963378" z="0.018814675958763457"/>
        <rgb name="irradiance" value="0.048657988685135635, 0.06613154809479678, 0.0830578492752613"/>
    </emitter>
    <emitter type="directional" id="light-027">
        <vector name="direction" x="-0.9096490246372603" y="-0.23425481446092078" z="0.3430208942300169"/>
        <rgb name="irradiance" value="0.05064755398059693, 0.0659111818963034, 0.07735938734462537"/>
    </emitter>
    <emitter type="directional" id="light-028">
        <vector name="direction" x="-0.7475299704769233" y="-0.6382590387463417" z="-0.18391395460205306"/>
        <rgb name="irradiance" value="0.046282229713401596, 0.06278867553542133, 0.08416914457697547"/>
    </emitter>
    <emitter type="directional" id="light-029">
        <vector name="direction" x="0.7709305988730116" y="-0.3002341690169912" z="0.5617165259060627"/>
        <rgb name="irradiance" value="0.03382145090971596, 0.06008126809484904, 0.10149879825584882"/>
    </emitter>
    <emitter type="directional" id="light-030">
        <vector name="direction" x="0.12068094755545203" y="-0.1326457612431388" z="0.9837892106144214"/>
        <rgb name="irradiance" value="0.04849591114077393, 0.05828273622403915, 0.07028671594200969"/>
    </emitter>
    <emitter type="directional" id="light-031">
        <vector name="direction" x="0.971094717231227" y="-0.17418509233634694" z="-0.16320111449797617"/>
        <rgb name="irradiance" value="0.0437792476067662, 0.058240654682306964, 0.07903309962041583"/>
    </emitter>
    <emitter type="directional" id="light-032">
        <vector name="direction" x="-0.0037254393858950586" y="-0.6387964979802414" z="-0.7693667235262787"/>
        <rgb name="irradiance" value="0.03702282777320303, 0.05770746312534605, 0.0951844462690327"/>
    </emitter>
    <emitter type="directional" id="light-033">
        <vector name="direction" x="-0.6948837781456375" y="-0.2650453920008189" z="0.6684964285986701"/>
        <rgb name="irradiance" value="0.042298928065659755, 0.05710367395076937, 0.07914510659976595"/>
    </emitter>
    <emitter type="directional" id="light-034">
        <vector name="direction" x="-0.42623884230492404" y="0.10209554540402124" z="-0.8988308789306327"/>
        <rgb name="irradiance" value="0.07441866355771225, 0.053208576279079926, 0.021701947380320684"/>
    </emitter>
    <emitter type="directional" id="light-035">
        <vector name="direction" x="0.4387591538215837" y="-0.19800721865655868" z="-0.8765178528117163"/>
        <rgb name="irradiance" value="0.04314905457681684, 0.057204447257386964, 0.07311916341816503"/>
    </emitter>
    <emitter type="directional" id="light-036">
        <vector name="direction" x="-0.7197866281218361" y="0.17141197684065532" z="-0.6726998916103496"/>
        <rgb name="irradiance" value="0.07820370603101363, 0.05201173533082754, 0.015370276916924807"/>
    </emitter>
    <emitter type="directional" id="light-037">
        <vector name="direction" x="0.4690679079821089" y="-0.3020731373858126" z="0.8298958473032503"/>
        <rgb name="irradiance" value="0.032692741941069865, 0.056763792616351616, 0.09533319505339061"/>
    </emitter>
    <emitter type="directional" id="light-038">
        <vector name="direction" x="-0.27714890498555594" y="-0.3256502094008491" z="0.9039581990238765"/>
        <rgb name="irradiance" value="0.03350966370692264, 0.0564500975534397, 0.09551879543429688"/>
    </emitter>
    <emitter type="directional" id="light-039">
        <vector name="direction" x="-0.9114223434724584" y="0.2644456773513228" z="-0.315242439321504"/>
        <rgb name="irradiance" value="0.0736351412581463, 0.05194341598668725, 0.014509679337223113"/>
    </emitter>
    <emitter type="directional" id="light-040">
        <vector name="direction" x="-0.776964090581842" y="-0.5625788937079027" z="0.2825452004560037"/>
        <rgb name="irradiance" value="0.034767701771168016, 0.05364715159168019, 0.08558136197700475"/>
    </emitter>
    <emitter type="directional" id="light-041">
        <vector name="direction" x="0.7817642356518598" y="-0.30168192875521765" z="-0.545740500346268"/>
        <rgb name="irradiance" value="0.030410687050633205, 0.05314136900368998, 0.08876213436125076"/>
    </emitter>
    <emitter type="directional" id="light-042">
        <vector name="direction" x="0.8956312285055622" y="-0.4186328128196773" z="0.15030392728170006"/>
        <rgb name="irradiance" value="0.025000595849550243, 0.051980911180675424, 0.10180589008995906"/>
    </emitter>
    <emitter type="directional" id="light-043">
        <vector name="direction" x="0.5640833643847447" y="-0.7130672512753607" z="0.4163472747394759"/>
        <rgb name="irradiance" value="0.020568184212642553, 0.05088179384883477, 0.12035666650681633"/>
    </emitter>
    <emitter type="directional" id="light-044">
        <vector name="direction" x="0.12771137562892784" y="-0.5964781236297759" z="0.792403718167746"/>
        <rgb name="irradiance" value="0.021477331090804484, 0.05067197411614224, 0.11372851886159782"/>
    </emitter>
    <emitter type="directional" id="light-045">
        <vector name="direction" x="0.9529105102503335" y="-0.06977836571029186" z="0.2951144509054916"/>
        <rgb name="irradiance" value="0.050471425548414654, 0.04879391911313891, 0.045917648753565944"/>
    </emitter>
    <emitter type="directional" id="light-046">
        <vector name="direction" x="0.6927042962884223" y="-0.6963631220992009" z="-0.18772096335735952"/>
        <rgb name="irradiance" value="0.020310897932406292, 0.049249457293560825, 0.11417897433763355"/>
    </emitter>
    <emitter type="directional" id="light-047">
        <vector name="direction" x="0.4370787617488792" y="-0.6019680469428675" z="-0.6682788538386173"/>
        <rgb name="irradiance" value="0.02415249179213875, 0.04852690429039734, 0.09789757970477296"/>
    </emitter>
    <emitter type="directional" id="light-048">
        <vector name="direction" x="-0.33766241545088366" y="-0.7622750295663545" z="-0.5521964075322187"/>
        <rgb name="irradiance" value="0.033354567690084505, 0.047940302326333874, 0.07260431160271429"/>
    </emitter>
    <emitter type="directional" id="light-049">
        <vector name="direction" x="0.6870867277147363" y="0.08270319046038765" z="0.7218531782058791"/>
        <rgb name="irradiance" value="0.05905675279365334, 0.04522695270349768, 0.01735656636856824"/>
    </emitter>
    <emitter type="directional" id="light-050">
        <vector name="direction" x="0.10901370934756192" y="0.16684658136950956" z="-0.979937870203817"/>
        <rgb name="irradiance" value="0.056135226218848665, 0.044519004637300075, 0.01915140531151278"/>
    </emitter>
    <emitter type="directional" id="light-051">
        <vector name="direction" x="-0.46663123279894303" y="-0.6452544900397604" z="0.6048982853836398"/>
        <rgb name="irradiance" value="0.02203260101184705, 0.04495960754745723, 0.09305632429197624"/>
    </emitter>
    <emitter type="directional" id="light-052">
        <vector name="direction" x="0.09568542818082043" y="-0.9475447156868596" z="-0.3049644415464882"/>
        <rgb name="irradiance" value="0.023517829121605226, 0.0443825941973131, 0.09046930988860996"/>
    </emitter>
    <emitter type="directional" id="light-053">
        <vector name="direction" x="0.040542198180266976" y="-0.9430308139949874" z="0.33022600446158623"/>
        <rgb name="irradiance" value="0.019978002832574757, 0.042753054595350636, 0.09619406753157995"/>
    </emitter>
    <emitter type="directional" id="light-054">
        <vector name="direction" x="-0.5025986640948488" y="-0.8568718139669161" z="0.1147400421784836"/>
        <rgb name="irradiance" value="0.025187709862749062, 0.042778958145002634, 0.07917105549041273"/>
    </emitter>
    <emitter type="directional" id="light-055">
        <vector name="direction" x="-0.41230864092506314" y="-0.8843939151514263" z="-0.21874411411889233"/>
        <rgb name="irradiance" value="0.02749005328367903, 0.04254250357095041, 0.07118452720267023"/>
    </emitter>
    <emitter type="directional" id="light-056">
        <vector name="direction" x="0.7982661280520007" y="0.12251754598923456" z="-0.5897123364231434"/>
        <rgb name="irradiance" value="0.04796726659829866, 0.04037878355887443, 0.02248727130038193"/>
    </emitter>
    <emitter type="directional" id="light-057">
        <vector name="direction" x="-0.9224756078033063" y="0.32510277214161754" z="0.2081992808675279"/>
        <rgb name="irradiance" value="0.04964158903075328, 0.038866952573261775, 0.009843360202302377"/>
    </emitter>
    <emitter type="directional" id="light-058">
        <vector name="direction" x="-0.3673003159531947" y="0.9266507506129616" z="0.08005538263675978"/>
        <rgb name="irradiance" value="0.043937431136166216, 0.03920241460394522, 0.0048193933427006265"/>
    </emitter>
    <emitter type="directional" id="light-059">
        <vector name="direction" x="-0.42045332681461706" y="0.6098745751931789" z="-0.6717678188953832"/>
        <rgb name="irradiance" value="0.04476071474325534, 0.036657411376768256, 0.007170239749538384"/>
    </emitter>
    <emitter type="directional" id="light-060">
        <vector name="direction" x="0.34595867904981253" y="0.7719560445523656" z="-0.5332883438339668"/>
        <rgb name="irradiance" value="0.03677501259597269, 0.03750042504913913, 0.006270784080957342"/>
    </emitter>
    <emitter type="directional" id="light-061">
        <vector name="direction" x="-0.49377859388891726" y="0.3150754527111081" z="0.8104999440567371"/>
        <rgb name="irradiance" value="0.042070876769104634, 0.0345474031985711, 0.010244825934189546"/>
    </emitter>
    <emitter type="directional" id="light-062">
        <vector name="direction" x="0.23829074068094924" y="0.5664795728260715" z="0.788871609627648"/>
        <rgb name="irradiance" value="0.04129491598146854, 0.03424937920273247, 0.008473014342694912"/>
    </emitter>
    <emitter type="directional" id="light-063">
        <vector name="direction" x="0.8408176406872133" y="0.50888462276306" z="0.18455930164715634"/>
        <rgb name="irradiance" value="0.04199438090976815, 0.03261718128356081, 0.008778229203306691"/>
    </emitter>
</scene>
