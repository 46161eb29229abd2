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
        <vector name="direction" x="-0.7937479508230801" y="-0.13762854156544962" z="-0.5924715816904036"/>
        <rgb name="irradiance" value="0.24874769041982725, 0.1827073511306838, 0.07061066467087589"/>
    </emitter>
    <emitter type="directional" id="light-005">
        <vector name="direction" x="-0.8023256246698897" y="-0.15584513908576134" z="-0.5761821627067355"/>
        <rgb name="irradiance" value="0.23160010789132365, 0.16808948062674944, 0.05464871561725662"/>
    </emitter>
    <emitter type="directional" id="light-006">
        <vector name="direction" x="-0.8064503901564859" y="-0.11629081656589844" z="-0.5797535805830684"/>
        <rgb name="irradiance" value="0.19060185308983407, 0.14137978326364, 0.059306764314426705"/>
    </emitter>
    <emitter type="directional" id="light-007">
        <vector name="direction" x="-0.7943565460141383" y="-0.1524699283629477" z="-0.5880056111547627"/>
        <rgb name="irradiance" value="0.18214805644643361, 0.1301798552767744, 0.052614354312296"/>
    </emitter>
    <emitter type="directional" id="light-008">
        <vector name="direction" x="-0.7058171732298202" y="-0.14928928659533494" z="-0.6924845318718115"/>
        <rgb name="irradiance" value="0.1098431724938889, 0.11104452500489925, 0.07451418327044268"/>
    </emitter>
    <emitter type="directional" id="light-009">
        <vector name="direction" x="-0.5970456542922062" y="-0.10247706007402496" z="-0.795634928123053"/>
        <rgb name="irradiance" value="0.1122023235052397, 0.10124153966012196, 0.06106040642063351"/>
    </emitter>
    <emitter type="directional" id="light-010">
        <vector name="direction" x="-0.8437835302521679" y="0.005556404362815172" z="-0.5366548988369952"/>
        <rgb name="irradiance" value="0.13839272434635203, 0.09502461543204956, 0.03658791622662099"/>
    </emitter>
    <emitter type="directional" id="light-011">
        <vector name="direction" x="-0.8678083771005334" y="-0.12257031701059738" z="-0.4815445337889946"/>
        <rgb name="irradiance" value="0.10934123590972934, 0.10059852555846338, 0.06100191321589001"/>
    </emitter>
    <emitter type="directional" id="light-012">
        <vector name="direction" x="-0.8245125546291012" y="-0.27830883405538015" z="-0.4926695039737372"/>
        <rgb name="irradiance" value="0.08750846389381717, 0.09995959155960342, 0.08360356257836539"/>
    </emitter>
    <emitter type="directional" id="light-013">
        <vector name="direction" x="-0.7592390690775865" y="-0.015761016458932842" z="-0.6506209544322881"/>
        <rgb name="irradiance" value="0.12946098357656502, 0.09189284274456229, 0.03779189882519539"/>
    </emitter>
    <emitter type="directional" id="light-014">
        <vector name="direction" x="-0.7217228767273784" y="-0.3097167370051813" z="-0.6190247426615683"/>
        <rgb name="irradiance" value="0.07998017144040376, 0.09448495565217681, 0.08355756842903714"/>
    </emitter>
    <emitter type="directional" id="light-015">
        <vector name="direction" x="-0.4329679228204766" y="-0.19771823691094292" z="-0.8794579447599246"/>
        <rgb name="irradiance" value="0.08493787456216269, 0.09213974004045608, 0.07729651837691318"/>
    </emitter>
    <emitter type="directional" id="light-016">
        <vector name="direction" x="-0.9106606396454944" y="-0.20681978019596373" z="-0.3576629389804769"/>
        <rgb name="irradiance" value="0.0849779031991752, 0.09067758057168267, 0.06919223583094113"/>
    </emitter>
    <emitter type="directional" id="light-017">
        <vector name="direction" x="-0.5904464115849969" y="-0.29148030207947295" z="-0.7526036596682609"/>
        <rgb name="irradiance" value="0.0779057122934359, 0.09124320487006082, 0.08297033682611898"/>
    </emitter>
    <emitter type="directional" id="light-018">
        <vector name="direction" x="-0.9769342719292597" y="-0.21285876140236054" z="-0.01704629063169783"/>
        <rgb name="irradiance" value="0.07483485047263233, 0.08565791645114622, 0.07912461181854279"/>
    </emitter>
    <emitter type="directional" id="light-019">
        <vector name="direction" x="-0.7936692137865337" y="-0.45624520959097503" z="-0.4024046319474378"/>
        <rgb name="irradiance" value="0.0676888328808506, 0.08353874831349904, 0.08752538649888368"/>
    </emitter>
    <emitter type="directional" id="light-020">
        <vector name="direction" x="-0.91062389893521" y="-0.34385660440360305" z="-0.22918715124557093"/>
        <rgb name="irradiance" value="0.06629632947185536, 0.07951184676206724, 0.07925833120822623"/>
    </emitter>
    <emitter type="directional" id="light-021">
        <vector name="direction" x="-0.6273717888580809" y="-0.5256830160757175" z="-0.5745102306787481"/>
        <rgb name="irradiance" value="0.06022355101984125, 0.0782445035723275, 0.08958262478477744"/>
    </emitter>
    <emitter type="directional" id="light-022">
        <vector name="direction" x="-0.45414628813008284" y="-0.4806158206036405" z="-0.7501730346814373"/>
        <rgb name="irradiance" value="0.05847369904058223, 0.07558110387238895, 0.0879157232765378"/>
    </emitter>
    <emitter type="directional" id="light-023">
        <vector name="direction" x="-0.9032332602682667" y="-0.2649986868532343" z="0.33755795578125436"/>
        <rgb name="irradiance" value="0.05496777705905689, 0.07328305219952296, 0.08941367352247687"/>
    </emitter>
    <emitter type="directional" id="light-024">
        <vector name="direction" x="-0.21054571825328425" y="-0.16292540285528392" z="-0.9639117250192843"/>
        <rgb name="irradiance" value="0.06454980364620372, 0.07017683667036788, 0.06162303936511477"/>
    </emitter>
    <emitter type="directional" id="light-025">
        <vector name="direction" x="-0.6912270119669486" y="-0.673465565696735" z="-0.26201020924387775"/>
        <rgb name="irradiance" value="0.05031980349442315, 0.06860117508139499, 0.09282434244716767"/>
    </emitter>
    <emitter type="directional" id="light-026">
        <vector name="direction" x="0.06987888976143763" y="-0.271227135900634" z="-0.9599754067250099"/>
        <rgb name="irradiance" value="0.05026430087029952, 0.06788901585431889, 0.08482756892002431"/>
    </emitter>
    <emitter type="directional" id="light-027">
        <vector name="direction" x="-0.8782300599316345" y="-0.47705792647606826" z="-0.0335811944223549"/>
        <rgb name="irradiance" value="0.04934216538562178, 0.06672875547169435, 0.08463481210255727"/>
    </emitter>
    <emitter type="directional" id="light-028">
        <vector name="direction" x="-0.36533883572622977" y="-0.7649761092109478" z="-0.5304140716899233"/>
        <rgb name="irradiance" value="0.04535455549670713, 0.06510107894516054, 0.0979069550988235"/>
    </emitter>
    <emitter type="directional" id="light-029">
        <vector name="direction" x="-0.24564455243357872" y="-0.40529368334092547" z="-0.8805656046562644"/>
        <rgb name="irradiance" value="0.04768039460146077, 0.06464134513505312, 0.08098288770111703"/>
    </emitter>
    <emitter type="directional" id="light-030">
        <vector name="direction" x="-0.7014857924466266" y="0.20258806980574348" z="-0.6832830723557489"/>
        <rgb name="irradiance" value="0.08215323527467899, 0.0553186556779471, 0.015743623379366186"/>
    </emitter>
    <emitter type="directional" id="light-031">
        <vector name="direction" x="-0.6934396552788578" y="-0.27881881939893677" z="0.6643805464007221"/>
        <rgb name="irradiance" value="0.04335650708713317, 0.05971641336497301, 0.08443729117427758"/>
    </emitter>
    <emitter type="directional" id="light-032">
        <vector name="direction" x="-0.7535852502811088" y="-0.6135681088312399" z="0.23588863131574306"/>
        <rgb name="irradiance" value="0.038473744181773566, 0.05951748261457237, 0.09631845828181047"/>
    </emitter>
    <emitter type="directional" id="light-033">
        <vector name="direction" x="0.7709305988730116" y="-0.3002341690169912" z="0.5617165259060627"/>
        <rgb name="irradiance" value="0.03382145090971596, 0.06008126809484904, 0.10149879825584882"/>
    </emitter>
    <emitter type="directional" id="light-034">
        <vector name="direction" x="0.12068094755545203" y="-0.1326457612431388" z="0.9837892106144214"/>
        <rgb name="irradiance" value="0.04849591114077393, 0.05828273622403915, 0.07028671594200969"/>
    </emitter>
    <emitter type="directional" id="light-035">
        <vector name="direction" x="0.971094717231227" y="-0.17418509233634694" z="-0.16320111449797617"/>
        <rgb name="irradiance" value="0.0437792476067662, 0.058240654682306964, 0.07903309962041583"/>
    </emitter>
    <emitter type="directional" id="light-036">
        <vector name="direction" x="-0.0027939297432187644" y="-0.6376877641539219" z="-0.7702898866043626"/>
        <rgb name="irradiance" value="0.036697371957969724, 0.0572047437886287, 0.094335516687373"/>
    </emitter>
    <emitter type="directional" id="light-037">
        <vector name="direction" x="0.4387591538215837" y="-0.19800721865655868" z="-0.8765178528117163"/>
        <rgb name="irradiance" value="0.04314905457681684, 0.057204447257386964, 0.07311916341816503"/>
    </emitter>
    <emitter type="directional" id="light-038">
        <vector name="direction" x="-0.4137477535988351" y="0.09630477093704712" z="-0.9052834845984326"/>
        <rgb name="irradiance" value="0.07287934204773525, 0.0524453003629434, 0.021923089966227622"/>
    </emitter>
    <emitter type="directional" id="light-039">
        <vector name="direction" x="0.4690679079821089" y="-0.3020731373858126" z="0.8298958473032503"/>
        <rgb name="irradiance" value="0.032692741941069865, 0.056763792616351616, 0.09533319505339061"/>
    </emitter>
    <emitter type="directional" id="light-040">
        <vector name="direction" x="-0.2761776422022086" y="-0.3285030517042523" z="0.9032229265074165"/>
        <rgb name="irradiance" value="0.03285860480101206, 0.055936238027572215, 0.0951558074462157"/>
    </emitter>
    <emitter type="directional" id="light-041">
        <vector name="direction" x="-0.426318199840748" y="-0.9035100829891404" z="-0.04384429747984064"/>
        <rgb name="irradiance" value="0.0328358843399967, 0.0541702408463815, 0.09720985692079157"/>
    </emitter>
    <emitter type="directional" id="light-042">
        <vector name="direction" x="0.7817642356518598" y="-0.30168192875521765" z="-0.545740500346268"/>
        <rgb name="irradiance" value="0.030410687050633205, 0.05314136900368998, 0.08876213436125076"/>
    </emitter>
    <emitter type="directional" id="light-043">
        <vector name="direction" x="0.8956312285055622" y="-0.4186328128196773" z="0.15030392728170006"/>
        <rgb name="irradiance" value="0.025000595849550243, 0.051980911180675424, 0.10180589008995906"/>
    </emitter>
    <emitter type="directional" id="light-044">
        <vector name="direction" x="0.9529105102503335" y="-0.06977836571029186" z="0.2951144509054916"/>
        <rgb name="irradiance" value="0.050471425548414654, 0.04879391911313891, 0.045917648753565944"/>
    </emitter>
    <emitter type="directional" id="light-045">
        <vector name="direction" x="0.12923288142815847" y="-0.5948475946565004" z="0.7933821282894842"/>
        <rgb name="irradiance" value="0.021295163198104147, 0.050231417939644384, 0.11267939602220045"/>
    </emitter>
    <emitter type="directional" id="light-046">
        <vector name="direction" x="0.5696670909468529" y="-0.7103452199028083" z="0.41338731723818156"/>
        <rgb name="irradiance" value="0.020148702547142062, 0.049823633984872495, 0.11773210336499144"/>
    </emitter>
    <emitter type="directional" id="light-047">
        <vector name="direction" x="-0.9548971332527872" y="0.10284337129967797" z="-0.27855826299954745"/>
        <rgb name="irradiance" value="0.06682601899627647, 0.04562618389898999, 0.016469246619181224"/>
    </emitter>
    <emitter type="directional" id="light-048">
        <vector name="direction" x="0.6946933028921953" y="-0.6945619878867343" z="-0.18704240134140807"/>
        <rgb name="irradiance" value="0.020132805637632707, 0.04886067368279081, 0.11328594254707607"/>
    </emitter>
    <emitter type="directional" id="light-049">
        <vector name="direction" x="-0.4537131384355113" y="-0.677431382389778" z="0.5789914594918243"/>
        <rgb name="irradiance" value="0.023387020140273117, 0.048031089166565955, 0.10042739404303096"/>
    </emitter>
    <emitter type="directional" id="light-050">
        <vector name="direction" x="0.4384749723000547" y="-0.598578711973326" z="-0.6704052686538348"/>
        <rgb name="irradiance" value="0.023887951157956087, 0.04797088357638609, 0.09666480896134"/>
    </emitter>
    <emitter type="directional" id="light-051">
        <vector name="direction" x="0.6870867277147363" y="0.08270319046038765" z="0.7218531782058791"/>
        <rgb name="irradiance" value="0.05905675279365334, 0.04522695270349768, 0.01735656636856824"/>
    </emitter>
    <emitter type="directional" id="light-052">
        <vector name="direction" x="0.09964841663659538" y="-0.9490271977386345" z="-0.2990277094420752"/>
        <rgb name="irradiance" value="0.02414772227168021, 0.045786866373133776, 0.09368894888229538"/>
    </emitter>
    <emitter type="directional" id="light-053">
        <vector name="direction" x="0.11330727523016286" y="0.16432775090766283" z="-0.9798764471409367"/>
        <rgb name="irradiance" value="0.05517566570624143, 0.0437722714159553, 0.018938594426702815"/>
    </emitter>
    <emitter type="directional" id="light-054">
        <vector name="direction" x="0.048227686362960286" y="-0.9446175505973524" z="0.32461018679569215"/>
        <rgb name="irradiance" value="0.020651598972768356, 0.044152466635943376, 0.09924862894510628"/>
    </emitter>
    <emitter type="directional" id="light-055">
        <vector name="direction" x="0.7982661280520007" y="0.12251754598923456" z="-0.5897123364231434"/>
        <rgb name="irradiance" value="0.04796726659829866, 0.04037878355887443, 0.02248727130038193"/>
    </emitter>
    <emitter type="directional" id="light-056">
        <vector name="direction" x="-0.9042529410391545" y="0.31242108069518887" z="0.2910664648483051"/>
        <rgb name="irradiance" value="0.04632249882672625, 0.03710693906001378, 0.011115771239994647"/>
    </emitter>
    <emitter type="directional" id="light-057">
        <vector name="direction" x="-0.8209860167065456" y="0.48531491845552577" z="-0.3007513762176766"/>
        <rgb name="irradiance" value="0.04452097468520611, 0.03429800451734432, 0.006997391852416688"/>
    </emitter>
    <emitter type="directional" id="light-058">
        <vector name="direction" x="-0.27842508740883853" y="0.9456622736325873" z="0.1679355082447609"/>
        <rgb name="irradiance" value="0.03841114424281724, 0.035822876740501254, 0.004341132624373764"/>
    </emitter>
    <emitter type="directional" id="light-059">
        <vector name="direction" x="-0.4684049604412689" y="0.301862260281936" z="0.8303468966952872"/>
        <rgb name="irradiance" value="0.04129868437916253, 0.03375440531427732, 0.010318592941422981"/>
    </emitter>
    <emitter type="directional" id="light-060">
        <vector name="direction" x="-0.30020331182965937" y="0.6803189269866219" z="-0.6686135873210143"/>
        <rgb name="irradiance" value="0.03970316051929676, 0.033762266811769186, 0.005956505309107976"/>
    </emitter>
    <emitter type="directional" id="light-061">
        <vector name="direction" x="0.8410324198321193" y="0.5085230464495744" z="0.18457730093642094"/>
        <rgb name="irradiance" value="0.04196603810668766, 0.03259357812252988, 0.008774647078308861"/>
    </emitter>
    <emitter type="directional" id="light-062">
        <vector name="direction" x="0.26874029225261525" y="0.5339643331041484" z="0.801661241605593"/>
        <rgb name="irradiance" value="0.038505535358331545, 0.03127303015751633, 0.00807564079921176"/>
    </emitter>
    <emitter type="directional" id="light-063">
        <vector name="direction" x="0.3927341274048732" y="0.755578785278862" z="-0.5242714987561808"/>
        <rgb name="irradiance" value="0.03147696842886065, 0.03240514194651116, 0.00548140872498061"/>
    </emitter>
</scene>
