<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>StrokeWarnings</name>
    <message>
        <location filename="../../ui/widgets/stroke_warnings.cpp" line="+21"/>
        <source>moved during rest</source>
        <translation>movido en reposo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>saturated</source>
        <translation>saturado</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>short rest</source>
        <translation>reposo corto</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>dropped samples</source>
        <translation>muestras perdidas</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>near resolution</source>
        <translation>cerca de la resolución</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>not refined</source>
        <translation>sin refinar</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>large tilt change</source>
        <translation>gran cambio de inclinación</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>truncated</source>
        <translation>truncado</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>The pointer moved while it should have been still before or after the stroke; tilt and gravity are less certain.</source>
        <translation>El apuntador se movió cuando debía estar quieto antes o después del trazo; la inclinación y la gravedad son menos seguras.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The acceleration reached the end of the sensor&apos;s range during the stroke.</source>
        <translation>La aceleración llegó al límite del rango del sensor durante el trazo.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The still time before or after the stroke was too short to measure the tilt well.</source>
        <translation>El tiempo quieto antes o después del trazo fue demasiado corto para medir bien la inclinación.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Samples were lost during the stroke; the distance may be wrong.</source>
        <translation>Se perdieron muestras durante el trazo; la distancia puede ser errónea.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Part of the motion may be below what the sensor can resolve.</source>
        <translation>Parte del movimiento puede estar por debajo de lo que el sensor puede resolver.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The start and end of the motion could not be found in the data; the button times were used.</source>
        <translation>No se encontraron en los datos el inicio y el final del movimiento; se usaron los tiempos del botón.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The pointer tilted by more than 5° during the stroke; gravity leaks into the distance.</source>
        <translation>El apuntador se inclinó más de 5° durante el trazo; la gravedad se filtra en la distancia.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The data ended before the rest after the stroke was complete.</source>
        <translation>Los datos terminaron antes de completarse el reposo posterior al trazo.</translation>
    </message>
</context>
<context>
    <name>accelnav::report::PdfReport</name>
    <message>
        <location filename="../../core/report/report_pdf.cpp" line="+185"/>
        <location line="+556"/>
        <source>accelnav experiment report</source>
        <translation>informe de experimento de accelnav</translation>
    </message>
    <message>
        <location line="-555"/>
        <source>Accuracy of the stroke length on recorded sessions, as the seed&apos;s chapter 4 reports it: Appendix A, Tables 4.2–4.3, Figures 4.10–4.11</source>
        <translation>Exactitud de la longitud de los trazos en sesiones grabadas, como la presenta el capítulo 4 de la tesis: Anexo A, tablas 4.2–4.3, figuras 4.10–4.11</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Made on %1</source>
        <translation>Generado el %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Data set</source>
        <translation>Datos</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibration</source>
        <translation>Calibración</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Configurations</source>
        <translation>Configuraciones</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not in the statistics</source>
        <translation>Fuera de la estadística</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Table 4.3 — distance error per configuration</source>
        <translation>Tabla 4.3 — error de la distancia por configuración</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Errors in cm; shares of strokes in %. σ: the stated uncertainty of each stroke.</source>
        <translation>Errores en cm; proporciones de trazos en %. σ: la incertidumbre declarada de cada trazo.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Table 4.2 — averages of the strokes</source>
        <translation>Tabla 4.2 — promedios de los trazos</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Figures 4.10 and 4.11 — %1</source>
        <translation>Figuras 4.10 y 4.11 — %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 strokes; RMS error %2 cm, mean %3 cm, median %4 cm, max %5 cm; %6 % under 1 cm.</source>
        <translation>%1 trazos; error RMS %2 cm, medio %3 cm, mediana %4 cm, máximo %5 cm; %6 % bajo 1 cm.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Appendix A — the strokes of the best configuration, %1</source>
        <translation>Anexo A — los trazos de la mejor configuración, %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Strokes %1–%2 of %3. Acceleration along the stroke, gravity removed, before ZVC.</source>
        <translation>Trazos %1–%2 de %3. Aceleración a lo largo del trazo, sin gravedad, antes de la ZVC.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 sessions read (%2 samples, %3 min of recording), %4 skipped.</source>
        <translation>%1 sesiones leídas (%2 muestras, %3 min de grabación), %4 omitidas.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>  … and %1 more</source>
        <translation>  … y %1 más</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Truth: every stroke is %1 cm long.</source>
        <translation>Referencia: cada trazo mide %1 cm.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Truth: a ground-truth file per session from %1, strokes matched by %2.</source>
        <translation>Referencia: un archivo de referencia por sesión de %1, trazos emparejados por %2.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>order</source>
        <translation>orden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>time</source>
        <translation>tiempo</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>None: the raw readings were taken as calibrated.</source>
        <translation>Ninguna: las lecturas en bruto se tomaron como calibradas.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1
Model %2, device %3, made %4, residual %5 mg.</source>
        <translation>%1
Modelo %2, dispositivo %3, creada %4, residuo %5 mg.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>not named</source>
        <translation>sin nombre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>at an unknown time</source>
        <translation>en fecha desconocida</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>the seed&apos;s own Appendix A (150 recorded strokes of 3 cm)</source>
        <translation>el propio Anexo A de la tesis (150 trazos grabados de 3 cm)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Best (lowest RMS error): %1</source>
        <translation>Mejor (menor error RMS): %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Skipped: %1</source>
        <translation>Omitida: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 strokes or sessions found no partner in the truth (listed in the JSON and CSV report).</source>
        <translation>%1 trazos o sesiones sin pareja en la referencia (listados en el informe JSON y CSV).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>About the seed&apos;s rows</source>
        <translation>Sobre las filas de la tesis</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>thesis-appendix-a is computed here from the appendix&apos;s 150 rows; its errors are against the nominal 3 cm and it states no uncertainty.</source>
        <translation>thesis-appendix-a se calcula aquí a partir de las 150 filas del anexo; sus errores son respecto a los 3 cm nominales y no declara incertidumbre.</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+31"/>
        <source>configuration</source>
        <translation>configuración</translation>
    </message>
    <message>
        <location line="-31"/>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>median</source>
        <translation>mediana</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>std</source>
        <translation>desv.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>min</source>
        <translation>mín.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>max</source>
        <translation>máx.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>signed</source>
        <translation>con signo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;0.5</source>
        <translation>&lt;0,5</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&lt;1</source>
        <translation>&lt;1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>≤1σ</source>
        <translation>≤1σ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>≤2σ</source>
        <translation>≤2σ</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>thesis Table 4.3 (printed)</source>
        <translation>tesis, tabla 4.3 (impresa)</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+21"/>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <location line="-21"/>
        <source>mean accel. (cm/s²)</source>
        <translation>acel. media (cm/s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>std accel. (cm/s²)</source>
        <translation>desv. acel. (cm/s²)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+21"/>
        <source>distance (cm)</source>
        <translation>distancia (cm)</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>thesis Table 4.2 (printed)</source>
        <translation>tesis, tabla 4.2 (impresa)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>#</source>
        <translation>n.º</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>session</source>
        <translation>sesión</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+50"/>
        <source>stroke</source>
        <translation>trazo</translation>
    </message>
    <message>
        <location line="-49"/>
        <source>mean (cm/s²)</source>
        <translation>media (cm/s²)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>std (cm/s²)</source>
        <translation>desv. (cm/s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>error (cm)</source>
        <translation>error (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>± (cm)</source>
        <translation>± (cm)</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Figure 4.10 — histogram of the distance error (bins of %1 cm)</source>
        <translation>Figura 4.10 — histograma del error de la distancia (clases de %1 cm)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+24"/>
        <source>distance error (cm)</source>
        <translation>error de la distancia (cm)</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>strokes</source>
        <translation>trazos</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Figure 4.11 — distance error of each stroke, with the RMS error</source>
        <translation>Figura 4.11 — error de la distancia de cada trazo, con el error RMS</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>error of the stroke</source>
        <translation>error del trazo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS error = %1 cm</source>
        <translation>error RMS = %1 cm</translation>
    </message>
    <message>
        <location line="+95"/>
        <source>accelnav experiment report — page %1 of %2</source>
        <translation>informe de experimento de accelnav — página %1 de %2</translation>
    </message>
</context>
<context>
    <name>accelnav::report::ThesisAppendix</name>
    <message>
        <location filename="../../core/report/thesis_appendix.cpp" line="+113"/>
        <source>The seed&apos;s Table 4.3 as printed (RMS %1 cm, mean %2, max %3, min %4, %5 % under 1 cm) is not what its own Appendix A gives: the %6 appendix rows give RMS %7 cm, mean %8, max %9, min %10 and %11 % under 1 cm. %12 appendix errors exceed the printed maximum, so the printed table was computed from another set of strokes than the appendix lists (the appendix also repeats some rows verbatim). Table 4.2&apos;s mean motion time, %13 s, agrees with the appendix&apos;s %14 s.</source>
        <translation>La tabla 4.3 de la tesis tal como se imprimió (RMS %1 cm, media %2, máx. %3, mín. %4, %5 % bajo 1 cm) no es lo que da su propio Anexo A: las %6 filas del anexo dan RMS %7 cm, media %8, máx. %9, mín. %10 y %11 % bajo 1 cm. %12 errores del anexo superan el máximo impreso, así que la tabla impresa se calculó con otro conjunto de trazos que el que lista el anexo (el anexo además repite algunas filas tal cual). El tiempo medio de movimiento de la tabla 4.2, %13 s, coincide con el del anexo, %14 s.</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationCheckPage</name>
    <message>
        <location filename="../../ui/calibration/calibration_check_page.cpp" line="+31"/>
        <source>Check: |a| must read 1 g</source>
        <translation>Comprobación: |a| debe marcar 1 g</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The new calibration is active. Hold the pointer still in a few orientations, tilted ones too: each should read 1 g within %1 mg.</source>
        <translation>La nueva calibración está activa. Mantenga quieto el apuntador en varias orientaciones, también inclinadas: cada una debe marcar 1 g con un margen de %1 mg.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Orientations checked</source>
        <translation>Orientaciones comprobadas</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>waiting for samples</source>
        <translation>esperando muestras</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>%1 %2: |a| = %3 g (%4 mg)</source>
        <translation>%1 %2: |a| = %3 g (%4 mg)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>tilted</source>
        <translation>inclinada</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 up</source>
        <translation>%1 hacia arriba</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>|a| = %1 g</source>
        <translation>|a| = %1 g</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 mg from 1 g</source>
        <translation>%1 mg respecto a 1 g</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>moving: hold the pointer still to read it</source>
        <translation>en movimiento: mantenga quieto el apuntador para leerlo</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationIntroPage</name>
    <message>
        <location filename="../../ui/calibration/calibration_intro_page.cpp" line="+18"/>
        <source>Six-position (seed §2.2.3): bias and scale per axis from the six axis poses</source>
        <translation>Seis posiciones (tesis §2.2.3): sesgo y escala por eje a partir de las seis posiciones de los ejes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Full model: bias, scale and cross-axis misalignment; nine or more poses, the six axes and tilted ones between them</source>
        <translation>Modelo completo: sesgo, escala y desalineación entre ejes; nueve o más posiciones, los seis ejes y otras inclinadas entre ellos</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Calibrate the accelerometer</source>
        <translation>Calibrar el acelerómetro</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gravity is the reference: held still, the sensor must read exactly 1 g.</source>
        <translation>La gravedad es la referencia: en reposo, el sensor debe marcar exactamente 1 g.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;p&gt;You will hold the pointer still in six orientations, each with one axis of the sensor straight up (x+, x−, y+, y−, z+, z−), in any order. Rest it against a firm surface such as a box or the edge of a table: the pose is recognised by itself and taken once it has been still for the hold time.&lt;/p&gt;&lt;p&gt;Then the wizard fits the calibration, shows its residual and verdict, saves it and makes it the active calibration, and finally lets you check that the pointer reads 1 g in any orientation.&lt;/p&gt;&lt;p&gt;The calibration works on raw readings: the active calibration is not applied while calibrating.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Mantendrá quieto el apuntador en seis orientaciones, cada una con un eje del sensor hacia arriba (x+, x−, y+, y−, z+, z−), en cualquier orden. Apóyelo en una superficie firme, como una caja o el borde de una mesa: la posición se reconoce sola y se toma cuando ha estado quieta durante el tiempo de espera.&lt;/p&gt;&lt;p&gt;Después el asistente ajusta la calibración, muestra su residuo y su veredicto, la guarda y la convierte en la calibración activa, y por último le permite comprobar que el apuntador marca 1 g en cualquier orientación.&lt;/p&gt;&lt;p&gt;La calibración trabaja sobre lecturas en bruto: la calibración activa no se aplica mientras se calibra.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Model</source>
        <translation>Modelo</translation>
    </message>
    <message>
        <location line="+12"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hold each pose still for</source>
        <translation>Mantener quieta cada posición durante</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples from</source>
        <translation>Muestras de</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Replay a calibration recording…</source>
        <translation>Reproducir una grabación de calibración…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No pointer at hand: replay a recorded calibration session as the source</source>
        <translation>Sin apuntador a mano: reproducir como fuente una sesión de calibración grabada</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Replay a calibration recording</source>
        <translation>Reproducir una grabación de calibración</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>an unknown device</source>
        <translation>un dispositivo desconocido</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 — receiving</source>
        <translation>%1 — recibiendo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 — no samples yet: connect a source in the main window</source>
        <translation>%1 — aún sin muestras: conecte una fuente en la ventana principal</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationPivotPage</name>
    <message>
        <location filename="../../ui/calibration/calibration_pivot_page.cpp" line="+24"/>
        <source>Fit now</source>
        <translation>Ajustar ahora</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start again</source>
        <translation>Empezar de nuevo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pivot about the tip</source>
        <translation>Pivotar sobre la punta</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Put the tip in a divot and hold the pointer still for 2 s. Then swing it about the tip in every direction for 10–20 s, keeping the tip in place, and hold still again: the tip&apos;s offset is fitted then. You may skip this step.</source>
        <translation>Apoye la punta en una muesca y mantenga quieto el apuntador durante 2 s. Luego gírelo sobre la punta en todas las direcciones durante 10–20 s, sin mover la punta, y vuelva a mantenerlo quieto: entonces se ajusta el desplazamiento de la punta. Puede omitir este paso.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Seen from above: the centre is straight up, each ring 15° more lean. The line is the pointer&apos;s axis, the green area the directions covered.</source>
        <translation>Visto desde arriba: el centro es la vertical, cada anillo 15° más de inclinación. La línea es el eje del apuntador; el área verde, las direcciones cubiertas.</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Fit the tip to the pivot recorded so far</source>
        <translation>Ajustar la punta con el pivote registrado hasta ahora</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Forget the pivot recorded so far and begin a new one</source>
        <translation>Olvidar el pivote registrado hasta ahora y empezar otro</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Tip offset not saved</source>
        <translation>Desplazamiento de la punta no guardado</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>Turning %1 s · the axis up to %2° from the start · %3 of %4 directions</source>
        <translation>Girando %1 s · el eje hasta %2° desde el inicio · %3 de %4 direcciones</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The recording is full: fit it or start again.</source>
        <translation>El registro está lleno: ajústelo o empiece de nuevo.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Waiting for the pivot…</source>
        <translation>Esperando el pivote…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>✓ Tip fitted — %1 cm from the sensor, residual %2 mm</source>
        <translation>✓ Punta ajustada — a %1 cm del sensor, residuo %2 mm</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>✗ Refused — pivot again as said below, or skip this step</source>
        <translation>✗ Rechazado — pivote de nuevo como se indica abajo, u omita este paso</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>tip offset (cm)</source>
        <translation>desplazamiento de la punta (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1σ (mm)</source>
        <translation>1σ (mm)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>gyro scale error (%)</source>
        <translation>error de escala del giroscopio (%)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>accelerometer turned from the gyro (°)</source>
        <translation>giro del acelerómetro respecto al giroscopio (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>distance</source>
        <translation>distancia</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>residual</source>
        <translation>residuo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>sweep</source>
        <translation>barrido</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1° at most, %2 s turning</source>
        <translation>%1° como máximo, %2 s girando</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Save the tip and check &gt;</source>
        <translation>Guardar la punta y comprobar &gt;</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Skip &gt;</source>
        <translation>Omitir &gt;</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Swing the pointer in every direction about the tip, not only back and forth.</source>
        <translation>Gire el apuntador sobre la punta en todas las direcciones, no solo adelante y atrás.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Swing it further from where it started, keeping the tip in the divot.</source>
        <translation>Gírelo más lejos de donde empezó, sin sacar la punta de la muesca.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hold still for 2 s first, then swing for longer: 10 to 20 s.</source>
        <translation>Manténgalo quieto 2 s primero y luego gírelo durante más tiempo: de 10 a 20 s.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>This pointer has no gyroscope: its tip offset cannot be fitted.</source>
        <translation>Este apuntador no tiene giroscopio: no se puede ajustar el desplazamiento de su punta.</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationPosesPage</name>
    <message>
        <location filename="../../ui/calibration/calibration_poses_page.cpp" line="+39"/>
        <source>Retake</source>
        <translation>Repetir</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Hold the pointer still in each pose</source>
        <translation>Mantenga quieto el apuntador en cada posición</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Any order. A pose is taken after it has been still for the hold time; keep holding to refine it.</source>
        <translation>En cualquier orden. Una posición se toma tras estar quieta el tiempo de espera; siga quieto para afinarla.</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Now</source>
        <translation>Ahora</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Stillness</source>
        <translation>Quietud</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Hold</source>
        <translation>Espera</translation>
    </message>
    <message>
        <location line="-50"/>
        <source>Messages</source>
        <translation>Mensajes</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Forget the chosen pose and take it again</source>
        <translation>Descartar la posición elegida y tomarla de nuevo</translation>
    </message>
    <message>
        <location line="+100"/>
        <source>no samples yet</source>
        <translation>aún sin muestras</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>x %1 g
y %2 g
z %3 g
|a| %4 g (raw)</source>
        <translation>x %1 g
y %2 g
z %3 g
|a| %4 g (bruto)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 up, %2° off</source>
        <translation>%1 hacia arriba, a %2°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>between axes (%1° from %2)</source>
        <translation>entre ejes (a %1° de %2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 mg</source>
        <translation>%1 mg</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: refining</source>
        <translation>%1: afinando</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %p%</source>
        <translation>%1: %p%</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>std %1 mg · residual %2 mg</source>
        <translation>desv. %1 mg · residuo %2 mg</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>std %1 mg · |raw| %2 g</source>
        <translation>desv. %1 mg · |bruto| %2 g</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>holding…</source>
        <translation>manteniendo…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>hold still</source>
        <translation>manténgalo quieto</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>waiting</source>
        <translation>pendiente</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Tilted poses: %1 (the full model needs %2 poses in all)</source>
        <translation>Posiciones inclinadas: %1 (el modelo completo necesita %2 posiciones en total)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>All poses taken: press Next to fit the calibration.</source>
        <translation>Todas las posiciones tomadas: pulse Siguiente para ajustar la calibración.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1 removed: hold it again to retake it.</source>
        <translation>%1 descartada: manténgala de nuevo para repetirla.</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationResultPage</name>
    <message>
        <location filename="../../ui/calibration/calibration_result_page.cpp" line="+27"/>
        <source>Make it the active calibration</source>
        <translation>Convertirla en la calibración activa</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The calibration</source>
        <translation>La calibración</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fitted so that every still pose reads 1 g. Check the verdict, then save it.</source>
        <translation>Ajustada para que cada posición en reposo marque 1 g. Revise el veredicto y guárdela.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Pose</source>
        <translation>Posición</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mean x (g)</source>
        <translation>media x (g)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mean y (g)</source>
        <translation>media y (g)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mean z (g)</source>
        <translation>media z (g)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>noise (mg)</source>
        <translation>ruido (mg)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>still (s)</source>
        <translation>quieta (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>residual (mg)</source>
        <translation>residuo (mg)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Save as</source>
        <translation>Guardar como</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+15"/>
        <source>Save and check &gt;</source>
        <translation>Guardar y comprobar &gt;</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Save and pivot &gt;</source>
        <translation>Guardar y pivotar &gt;</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>✓ Accepted — RMS residual %1 mg</source>
        <translation>✓ Aceptada — residuo RMS %1 mg</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>✗ Refused — go back and retake the poses named below</source>
        <translation>✗ Rechazada — vuelva atrás y repita las posiciones indicadas abajo</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>model</source>
        <translation>modelo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>full (matrix · (raw − bias))</source>
        <translation>completo (matriz · (bruto − sesgo))</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>six-position ((raw − bias) / scale)</source>
        <translation>seis posiciones ((bruto − sesgo) / escala)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>bias (g)</source>
        <translation>sesgo (g)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>scale (g/g)</source>
        <translation>escala (g/g)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>matrix</source>
        <translation>matriz</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>misalignment (°)</source>
        <translation>desalineación (°)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>gyro bias (°/s)</source>
        <translation>sesgo del giroscopio (°/s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>± (°/s, 1σ)</source>
        <translation>± (°/s, 1σ)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>gyro scale error (%)</source>
        <translation>error de escala del giroscopio (%)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>± (%, 1σ)</source>
        <translation>± (%, 1σ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>accelerometer turned from the gyro (°)</source>
        <translation>giro del acelerómetro respecto al giroscopio (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>± (°, 1σ)</source>
        <translation>± (°, 1σ)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RMS residual</source>
        <translation>residuo RMS</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 mg</source>
        <translation>%1 mg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>poses</source>
        <translation>posiciones</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Calibration not saved</source>
        <translation>Calibración no guardada</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Save the calibration</source>
        <translation>Guardar la calibración</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrations (*.json);;All files (*)</source>
        <translation>Calibraciones (*.json);;Todos los archivos (*)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationStatus</name>
    <message>
        <location filename="../../ui/live/calibration_status.cpp" line="+25"/>
        <source>made for “%1”, connected: “%2”</source>
        <translation>hecha para «%1», conectado: «%2»</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>made at ±%1 g, the pointer runs at ±%2 g</source>
        <translation>hecha a ±%1 g, el apuntador trabaja a ±%2 g</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>tip %1 cm</source>
        <translation>punta a %1 cm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 · gyro bias</source>
        <translation>%1 · sesgo del giroscopio</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 · no gyro bias</source>
        <translation>%1 · sin sesgo del giroscopio</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>gyro bias, no tip offset</source>
        <translation>sesgo del giroscopio, sin desplazamiento de la punta</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&lt;b&gt;Calibration:&lt;/b&gt;</source>
        <translation>&lt;b&gt;Calibración:&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Load…</source>
        <translation>Cargar…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Make a calibration file the active calibration</source>
        <translation>Convertir un archivo de calibración en la calibración activa</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrate…</source>
        <translation>Calibrar…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open the calibration wizard: six still poses</source>
        <translation>Abrir el asistente de calibración: seis posiciones en reposo</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>⚠ No calibration: raw readings are taken as calibrated</source>
        <translation>⚠ Sin calibración: las lecturas en bruto se toman como calibradas</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>full model</source>
        <translation>modelo completo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>six-position</source>
        <translation>seis posiciones</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>undated</source>
        <translation>sin fecha</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>unknown device</source>
        <translation>dispositivo desconocido</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, %2 · %3 · ±%4 g · residual %5 mg</source>
        <translation>%1, %2 · %3 · ±%4 g · residuo %5 mg</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>⚠ Calibration %1</source>
        <translation>⚠ Calibración %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>factory calibration of the simulated pointer (full model, ±%1 g)</source>
        <translation>calibración de fábrica del apuntador simulado (modelo completo, ±%1 g)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The simulated pointer comes with the calibration of its own simulated device, as a factory calibration would. A real pointer needs a calibration of its own: load one or run the wizard (Calibrate…).</source>
        <translation>El apuntador simulado trae la calibración de su propio dispositivo simulado, como lo haría una calibración de fábrica. Un apuntador real necesita su propia calibración: cargue una o use el asistente (Calibrar…).</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationWizard</name>
    <message>
        <location filename="../../ui/calibration/calibration_wizard.cpp" line="+44"/>
        <source>Calibration wizard</source>
        <translation>Asistente de calibración</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Next &gt;</source>
        <translation>Siguiente &gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt; Back</source>
        <translation>&lt; Atrás</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Finish</source>
        <translation>Terminar</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>%1 of %2 poses: add tilted poses between the axes too</source>
        <translation>%1 de %2 posiciones: añada también posiciones inclinadas entre los ejes</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>still to take: %1</source>
        <translation>faltan: %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The calibration was refused; it cannot be saved.</source>
        <translation>La calibración fue rechazada; no se puede guardar.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>The pivot was refused, or no calibration was saved; the tip offset cannot be saved.</source>
        <translation>El pivote fue rechazado o no se guardó ninguna calibración; no se puede guardar el desplazamiento de la punta.</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>%1 captured. Keep still to refine it, or turn to the next pose.</source>
        <translation>%1 tomada. Siga quieto para afinarla o gire a la siguiente posición.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 done: %2 s still, %3 mg noise.</source>
        <translation>%1 lista: %2 s quieta, %3 mg de ruido.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 done.</source>
        <translation>%1 lista.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 refused: the pointer is moving (%2 mg, at most %3 mg). Rest it against something firm.</source>
        <translation>%1 rechazada: el apuntador se mueve (%2 mg, como máximo %3 mg). Apóyelo en algo firme.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 refused: the orientation drifted by %2° while held (at most %3°).</source>
        <translation>%1 rechazada: la orientación derivó %2° mientras se mantenía (como máximo %3°).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 is captured already: turn to a pose not yet taken, or retake it.</source>
        <translation>%1 ya está tomada: gire a una posición aún no tomada, o repítala.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not a calibration pose: %1° from %2 (at most %3°). Put one axis straight up.</source>
        <translation>No es una posición de calibración: a %1° de %2 (como máximo %3°). Ponga un eje hacia arriba.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No poses</source>
        <translation>Sin posiciones</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unsupported model</source>
        <translation>Modelo no admitido</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Invalid pose</source>
        <translation>Posición no válida</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Missing pose</source>
        <translation>Falta una posición</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Too few poses</source>
        <translation>Muy pocas posiciones</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Poses too alike</source>
        <translation>Posiciones demasiado parecidas</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit did not converge</source>
        <translation>El ajuste no convergió</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pose not still</source>
        <translation>Posición no quieta</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Axis inverted</source>
        <translation>Eje invertido</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Implausible scale</source>
        <translation>Escala inverosímil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Residual too large</source>
        <translation>Residuo demasiado grande</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pose far from its axis</source>
        <translation>Posición lejos de su eje</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Few spare poses</source>
        <translation>Pocas posiciones de sobra</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Repeated pose</source>
        <translation>Posición repetida</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detection</source>
        <translation>Detección</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gyro alignment not fitted</source>
        <translation>Alineación del giroscopio no ajustada</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Too short a pivot</source>
        <translation>Pivote demasiado corto</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Turned about one axis only</source>
        <translation>Giro sobre un solo eje</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sweep too small</source>
        <translation>Barrido demasiado pequeño</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No gyroscope</source>
        <translation>Sin giroscopio</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accelerometer partly calibrated</source>
        <translation>Acelerómetro calibrado en parte</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ChainedPathView</name>
    <message>
        <location filename="../../ui/widgets/chained_path_view.cpp" line="+44"/>
        <source>strokes</source>
        <translation>trazos</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>reference</source>
        <translation>referencia</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>tip ± 1σ</source>
        <translation>punta ± 1σ</translation>
    </message>
    <message>
        <location line="+106"/>
        <source>Top view (Pnx against Pny)</source>
        <translation>Vista superior (Pnx contra Pny)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Side view (Pnx against Pnz)</source>
        <translation>Vista lateral (Pnx contra Pnz)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pnz (cm)</source>
        <translation>Pnz (cm)</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Tip x %1  y %2  z %3 cm · %4 ± %5 cm from the reference</source>
        <translation>Punta x %1  y %2  z %3 cm · %4 ± %5 cm de la referencia</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>heading %1°</source>
        <translation>rumbo %1°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>heading not observed (accelerometer only)</source>
        <translation>rumbo no observado (solo acelerómetro)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (stroke in progress)</source>
        <translation> (trazo en curso)</translation>
    </message>
    <message numerus="yes">
        <location line="+38"/>
        <source>%n stroke(s) since the reference</source>
        <translation>
            <numerusform>%n trazo desde la referencia</numerusform>
            <numerusform>%n trazos desde la referencia</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ExperimentReportWindow</name>
    <message>
        <location filename="../../ui/report/experiment_report_window.cpp" line="+79"/>
        <source>Experiment report — accelnav</source>
        <translation>Informe de experimento — accelnav</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>&lt;b&gt;Sessions&lt;/b&gt;</source>
        <translation>&lt;b&gt;Sesiones&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Add sessions…</source>
        <translation>Añadir sesiones…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add folder…</source>
        <translation>Añadir carpeta…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&lt;b&gt;Calibration&lt;/b&gt;</source>
        <translation>&lt;b&gt;Calibración&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+146"/>
        <source>none (raw readings)</source>
        <translation>ninguna (lecturas en bruto)</translation>
    </message>
    <message>
        <location line="-144"/>
        <source>Choose…</source>
        <translation>Elegir…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&lt;b&gt;Truth&lt;/b&gt;</source>
        <translation>&lt;b&gt;Referencia&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Every stroke is</source>
        <translation>Cada trazo mide</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ground-truth folder</source>
        <translation>Carpeta de referencia</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>by time</source>
        <translation>por tiempo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>by order</source>
        <translation>por orden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Match strokes</source>
        <translation>Emparejar trazos</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&lt;b&gt;Configurations&lt;/b&gt;</source>
        <translation>&lt;b&gt;Configuraciones&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>e.g. improved,segmentation=button</source>
        <translation>p. ej. improved,segmentation=button</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add</source>
        <translation>Añadir</translation>
    </message>
    <message>
        <location line="-79"/>
        <source>Run the report</source>
        <translation>Generar el informe</translation>
    </message>
    <message>
        <location line="+99"/>
        <source>Choose sessions, the truth and the configurations, then run the report.</source>
        <translation>Elija las sesiones, la referencia y las configuraciones, y genere el informe.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>configuration</source>
        <translation>configuración</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS (cm)</source>
        <translation>RMS (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mean (cm)</source>
        <translation>media (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>median (cm)</source>
        <translation>mediana (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>std (cm)</source>
        <translation>desv. (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>min (cm)</source>
        <translation>mín. (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>max (cm)</source>
        <translation>máx. (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>signed (cm)</source>
        <translation>con signo (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&lt; 0.5 cm</source>
        <translation>&lt; 0,5 cm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt; 1 cm</source>
        <translation>&lt; 1 cm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>≤ 1σ</source>
        <translation>≤ 1σ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>≤ 2σ</source>
        <translation>≤ 2σ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mean distance (cm)</source>
        <translation>distancia media (cm)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Figure 4.10 — error histogram</source>
        <translation>Figura 4.10 — histograma del error</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+6"/>
        <source>distance error (cm)</source>
        <translation>error de la distancia (cm)</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>strokes</source>
        <translation>trazos</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Figure 4.11 — error per stroke (click a stroke to review it)</source>
        <translation>Figura 4.11 — error por trazo (pulse un trazo para revisarlo)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+13"/>
        <source>stroke</source>
        <translation>trazo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>#</source>
        <translation>n.º</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>session</source>
        <translation>sesión</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mean accel. (cm/s²)</source>
        <translation>acel. media (cm/s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>std accel. (cm/s²)</source>
        <translation>desv. acel. (cm/s²)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>distance (cm)</source>
        <translation>distancia (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>error (cm)</source>
        <translation>error (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>± (cm)</source>
        <translation>± (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Double-click a stroke to open it in the session review.</source>
        <translation>Haga doble clic en un trazo para abrirlo en la revisión de la sesión.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Report</source>
        <translation>Informe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Run</source>
        <translation>Generar</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export PDF…</source>
        <translation>Exportar PDF…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export CSV…</source>
        <translation>Exportar CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export JSON…</source>
        <translation>Exportar JSON…</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>Not a configuration: %1</source>
        <translation>No es una configuración: %1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Sessions for the report</source>
        <translation>Sesiones para el informe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>A folder of sessions</source>
        <translation>Una carpeta de sesiones</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Calibration for the report</source>
        <translation>Calibración para el informe</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Folder of ground-truth files</source>
        <translation>Carpeta de archivos de referencia</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Tick at least one configuration.</source>
        <translation>Marque al menos una configuración.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Processing the sessions…</source>
        <translation>Procesando las sesiones…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Processing the sessions… %1 of %2</source>
        <translation>Procesando las sesiones… %1 de %2</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The report was cancelled.</source>
        <translation>Se canceló el informe.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1 sessions read, %2 skipped, %3 strokes or sessions without a partner in the truth.</source>
        <translation>%1 sesiones leídas, %2 omitidas, %3 trazos o sesiones sin pareja en la referencia.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Skipped: %1</source>
        <translation>Omitida: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>the lowest RMS error</source>
        <translation>el menor error RMS</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>error of the stroke</source>
        <translation>error del trazo</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>RMS error = %1 cm</source>
        <translation>error RMS = %1 cm</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>Export the report as PDF</source>
        <translation>Exportar el informe en PDF</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+9"/>
        <location line="+10"/>
        <source>Report not exported</source>
        <translation>Informe no exportado</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>Folder for the report&apos;s CSV tables</source>
        <translation>Carpeta para las tablas CSV del informe</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Export the report as JSON</source>
        <translation>Exportar el informe en JSON</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::FileChoosers</name>
    <message>
        <location filename="../../ui/widgets/file_choosers.cpp" line="+13"/>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Calibrations (*.json);;All files (*)</source>
        <translation>Calibraciones (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Calibration not read</source>
        <translation>Calibración no leída</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::IgtlSettingsDialog</name>
    <message>
        <location filename="../../ui/live/igtl_settings_dialog.cpp" line="+17"/>
        <source>Serve the tip pose over OpenIGTLink</source>
        <translation>Servir la pose de la punta por OpenIGTLink</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>OpenIGTLink</source>
        <translation>OpenIGTLink</translation>
    </message>
    <message>
        <location line="+10"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Address</source>
        <translation>Dirección</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Port</source>
        <translation>Puerto</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TRANSFORM rate</source>
        <translation>Frecuencia de TRANSFORM</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>3D Slicer: OpenIGTLinkIF, a client connector to this address and port; the transform is StylusTipToReference (mm), each stroke&apos;s result the text StrokeResult.</source>
        <translation>3D Slicer: OpenIGTLinkIF, un conector cliente a esta dirección y puerto; la transformación es StylusTipToReference (mm) y el resultado de cada trazo, el texto StrokeResult.</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Not an IP address: the server will not start.</source>
        <translation>No es una dirección IP: el servidor no arrancará.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Only programs on this computer can connect.</source>
        <translation>Solo pueden conectarse programas de este ordenador.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>⚠ Other computers on the network can connect and read the pointer&apos;s position.</source>
        <translation>⚠ Otros ordenadores de la red pueden conectarse y leer la posición del apuntador.</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ImuReviewPanel</name>
    <message>
        <location filename="../../ui/review/imu_review_panel.cpp" line="+44"/>
        <source>Acceleration, raw</source>
        <translation>Aceleración en bruto</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Angular rate, raw</source>
        <translation>Velocidad angular en bruto</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>g</source>
        <translation>g</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <location line="+95"/>
        <source>accelnav stroke of a 6-axis pointer</source>
        <translation>trazo de accelnav de un apuntador de 6 ejes</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::LivePlots</name>
    <message>
        <location filename="../../ui/live/live_plots.cpp" line="+42"/>
        <source>Acceleration</source>
        <translation>Aceleración</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+18"/>
        <location line="+8"/>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <location line="-25"/>
        <source>acceleration (g)</source>
        <translation>aceleración (g)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>button held</source>
        <translation>botón pulsado</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 raw</source>
        <translation>%1 bruta</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 filtered</source>
        <translation>%1 filtrada</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Angular rate</source>
        <translation>Velocidad angular</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>rate (°/s)</source>
        <translation>velocidad (°/s)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ω%1</source>
        <translation>ω%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+204"/>
        <source>Roll and pitch</source>
        <translation>Roll y pitch</translation>
    </message>
    <message>
        <location line="-202"/>
        <source>angle (°)</source>
        <translation>ángulo (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll φ</source>
        <translation>roll φ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pitch θ</source>
        <translation>pitch θ</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 estimate</source>
        <translation>estimación de %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>heading ψ (right)</source>
        <translation>rumbo ψ (dcha.)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>heading (°)</source>
        <translation>rumbo (°)</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>Roll, pitch and heading</source>
        <translation>Roll, pitch y rumbo</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>calibrated, filtered (g)</source>
        <translation>calibrada, filtrada (g)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>raw (g)</source>
        <translation>bruta (g)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::MainWindow</name>
    <message>
        <location filename="../../ui/live/main_window.cpp" line="+113"/>
        <source>accelnav — navigation console</source>
        <translation>accelnav — consola de navegación</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Source</source>
        <translation>Fuente</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>● Record</source>
        <translation>● Grabar</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Record the session to a file</source>
        <translation>Grabar la sesión en un archivo</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Calibration</source>
        <translation>Calibración</translation>
    </message>
    <message>
        <location line="+95"/>
        <source>Calibration not loaded: %1</source>
        <translation>Calibración no cargada: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+420"/>
        <source>not recording</source>
        <translation>sin grabar</translation>
    </message>
    <message>
        <location line="-384"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Replay a session…</source>
        <translation>&amp;Reproducir una sesión…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Re&amp;view a session…</source>
        <translation>Re&amp;visar una sesión…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Acquisition</source>
        <translation>Ad&amp;quisición</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+185"/>
        <location line="+8"/>
        <source>&amp;Connect</source>
        <translation>&amp;Conectar</translation>
    </message>
    <message>
        <location line="-181"/>
        <source>Recording &amp;folder…</source>
        <translation>&amp;Carpeta de grabaciones…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refresh serial &amp;ports</source>
        <translation>Actualizar &amp;puertos serie</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>&amp;Calibration</source>
        <translation>Ca&amp;libración</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibration &amp;wizard…</source>
        <translation>&amp;Asistente de calibración…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Load calibration…</source>
        <translation>&amp;Cargar calibración…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Clear calibration</source>
        <translation>&amp;Quitar la calibración</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Filtered acceleration</source>
        <translation>Aceleración &amp;filtrada</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Plot &amp;history</source>
        <translation>&amp;Historial de las gráficas</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Clear strokes</source>
        <translation>&amp;Borrar los trazos</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Settings</source>
        <translation>A&amp;justes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Live &amp;preset</source>
        <translation>&amp;Preajuste en vivo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>improved (default)</source>
        <translation>mejorado (predeterminado)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>thesis (the seed&apos;s pipeline)</source>
        <translation>tesis (el proceso de la tesis)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>System</source>
        <translation>Sistema</translation>
    </message>
    <message>
        <location line="-80"/>
        <source>&amp;Help</source>
        <translation>Ay&amp;uda</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About accelnav</source>
        <translation>&amp;Acerca de accelnav</translation>
    </message>
    <message>
        <location line="+321"/>
        <source>preset: %1</source>
        <translation>preajuste: %1</translation>
    </message>
    <message>
        <location line="-168"/>
        <source>Choose a serial port first</source>
        <translation>Elija primero un puerto serie</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: no such file</source>
        <translation>%1: no existe el archivo</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <location line="+102"/>
        <source>gyro bias x %1 y %2 z %3 °/s</source>
        <translation>sesgo del giroscopio x %1 y %2 z %3 °/s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>(settling, ±%1 °/s)</source>
        <translation>(estabilizándose, ±%1 °/s)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>gyro bias: waiting for the first rest</source>
        <translation>sesgo del giroscopio: esperando el primer reposo</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>⚠ %1</source>
        <translation>⚠ %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>● %1 (%2 samples)</source>
        <translation>● %1 (%2 muestras)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>saved %1</source>
        <translation>guardado %1</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>%1: the folder cannot be created</source>
        <translation>%1: no se puede crear la carpeta</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>● %1</source>
        <translation>● %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 samples</source>
        <translation>%1 muestras</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 bad frames</source>
        <translation>%1 tramas erróneas</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 dropped</source>
        <translation>%1 perdidas</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 reconnects</source>
        <translation>%1 reconexiones</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>⚠ NO DATA for %1 s — check the pointer and the receiver</source>
        <translation>⚠ SIN DATOS desde hace %1 s — revise el apuntador y el receptor</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>⚠ DISCONNECTED — retrying</source>
        <translation>⚠ DESCONECTADO — reintentando</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>⚠ NO DATA for %1 s</source>
        <translation>⚠ SIN DATOS desde hace %1 s</translation>
    </message>
    <message>
        <location line="+105"/>
        <source>Calibration saved to %1</source>
        <translation>Calibración guardada en %1</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>Load a calibration</source>
        <translation>Cargar una calibración</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Replay a session</source>
        <translation>Reproducir una sesión</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Review a session</source>
        <translation>Revisar una sesión</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Folder for recordings</source>
        <translation>Carpeta de grabaciones</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Language</source>
        <translation>Idioma</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The language changes the next time accelnav starts.</source>
        <translation>El idioma cambiará la próxima vez que se inicie accelnav.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>About accelnav</source>
        <translation>Acerca de accelnav</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;accelnav %1&lt;/h3&gt;&lt;p&gt;Navigation console for a hand-held surgical pointer with a 3-axis MEMS accelerometer: calibration, live strokes with their length and uncertainty, and offline review.&lt;/p&gt;&lt;p&gt;After the thesis “Localizador espacial para cirugía basado en acelerometría MEMS”.&lt;/p&gt;&lt;p&gt;How a stroke is measured, with the thesis&apos;s equations: docs/pipeline.md; the session and calibration files: docs/formats.md.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;accelnav %1&lt;/h3&gt;&lt;p&gt;Consola de navegación para un apuntador quirúrgico de mano con un acelerómetro MEMS de 3 ejes: calibración, trazos en vivo con su longitud e incertidumbre, y revisión posterior.&lt;/p&gt;&lt;p&gt;Basada en la tesis «Localizador espacial para cirugía basado en acelerometría MEMS».&lt;/p&gt;&lt;p&gt;Cómo se mide un trazo, con las ecuaciones de la tesis: docs/pipeline.md; los archivos de sesión y de calibración: docs/formats.md.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="-889"/>
        <source>Stopped</source>
        <translation>Detenido</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connecting…</source>
        <translation>Conectando…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connected</source>
        <translation>Conectado</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No data</source>
        <translation>Sin datos</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disconnected</source>
        <translation>Desconectado</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Finished</source>
        <translation>Terminado</translation>
    </message>
    <message>
        <location line="+192"/>
        <source>New &amp;experiment report…</source>
        <translation>Nuevo informe de &amp;experimento…</translation>
    </message>
    <message>
        <location line="-107"/>
        <source>Stroke</source>
        <translation>Trazo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path since reference</source>
        <translation>Recorrido desde la referencia</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>tip %1 ± %2 cm from the reference</source>
        <translation>punta a %1 ± %2 cm de la referencia</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Reference set at %1 s: the tip is the origin</source>
        <translation>Referencia fijada en %1 s: la punta es el origen</translation>
    </message>
    <message>
        <location line="+73"/>
        <source>Set &amp;reference</source>
        <translation>Fijar &amp;referencia</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The tip, held still, becomes the origin of the chained position</source>
        <translation>La punta, quieta, pasa a ser el origen de la posición encadenada</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>&amp;OpenIGTLink…</source>
        <translation>&amp;OpenIGTLink…</translation>
    </message>
    <message>
        <location line="+153"/>
        <source>OpenIGTLink off</source>
        <translation>OpenIGTLink apagado</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>OpenIGTLink: not serving</source>
        <translation>OpenIGTLink: sin servir</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>StylusTipToReference (TRANSFORM, mm) at %1 Hz and StrokeResult (STRING)</source>
        <translation>StylusTipToReference (TRANSFORM, mm) a %1 Hz y StrokeResult (STRING)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>OpenIGTLink %1 · clients: %2</source>
        <translation>OpenIGTLink %1 · clientes: %2</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::PosePicture</name>
    <message>
        <location filename="../../ui/calibration/pose_picture.cpp" line="+286"/>
        <source>%1 up</source>
        <translation>%1 arriba</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ReviewFigures</name>
    <message>
        <location filename="../../ui/review/review_figures.cpp" line="+62"/>
        <source>Fig. 4.1 Acceleration, calibrated</source>
        <translation>Fig. 4.1 Aceleración calibrada</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fig. 4.6 Velocity, uncompensated</source>
        <translation>Fig. 4.6 Velocidad no compensada</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fig. 4.8 Velocity, compensated</source>
        <translation>Fig. 4.8 Velocidad compensada</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>g</source>
        <translation>g</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>cm/s</source>
        <translation>cm/s</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>roll φ</source>
        <translation>roll φ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pitch θ</source>
        <translation>pitch θ</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 estimate</source>
        <translation>estimación de %1</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>accelnav stroke figures</source>
        <translation>figuras de trazos de accelnav</translation>
    </message>
    <message>
        <location line="-127"/>
        <source>Fig. 4.2 Acceleration, filtered</source>
        <translation>Fig. 4.2 Aceleración filtrada</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fig. 4.3 Roll, pitch, estimate</source>
        <translation>Fig. 4.3 Roll, pitch y estimación</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Fig. 4.4 Transformed acceleration</source>
        <translation>Fig. 4.4 Aceleración transformada</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fig. 4.5 Acceleration, uncompensated</source>
        <translation>Fig. 4.5 Aceleración no compensada</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fig. 4.7 Acceleration, compensated</source>
        <translation>Fig. 4.7 Aceleración compensada</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ReviewJob</name>
    <message>
        <location filename="../../ui/review/review_job.cpp" line="+385"/>
        <source>Reading the session</source>
        <translation>Leyendo la sesión</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Running the pipeline</source>
        <translation>Procesando la sesión</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::SessionReviewWindow</name>
    <message>
        <location filename="../../ui/review/session_review.cpp" line="+85"/>
        <source>accelnav — session review</source>
        <translation>accelnav — revisión de sesiones</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>Session not read</source>
        <translation>Sesión no leída</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cancelled</source>
        <translation>Cancelado</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Review</source>
        <translation>Revisión</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open session…</source>
        <translation>Abrir sesión…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibration…</source>
        <translation>Calibración…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> Preset </source>
        <translation> Preajuste </translation>
    </message>
    <message>
        <location line="-100"/>
        <location line="+3"/>
        <source>improved</source>
        <translation>mejorado</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>thesis</source>
        <translation>tesis</translation>
    </message>
    <message>
        <location line="+108"/>
        <source> Integrator </source>
        <translation> Integrador </translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+4"/>
        <location line="+4"/>
        <source>preset&apos;s</source>
        <translation>del preajuste</translation>
    </message>
    <message>
        <location line="-5"/>
        <source> Segmentation </source>
        <translation> Segmentación </translation>
    </message>
    <message>
        <location line="+4"/>
        <source> ZVC </source>
        <translation> ZVC </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export results…</source>
        <translation>Exportar resultados…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export figures…</source>
        <translation>Exportar figuras…</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>accelnav — %1</source>
        <translation>accelnav — %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Reading the session…</source>
        <translation>Leyendo la sesión…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>not used (raw readings taken as calibrated): %1</source>
        <translation>no usada (lecturas en bruto tomadas como calibradas): %1</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Running %1…</source>
        <translation>Procesando %1…</translation>
    </message>
    <message numerus="yes">
        <location line="+38"/>
        <source>%1: %n stroke(s) in %2 s</source>
        <translation>
            <numerusform>%1: %n trazo en %2 s</numerusform>
            <numerusform>%1: %n trazos en %2 s</numerusform>
        </translation>
    </message>
    <message>
        <location line="+43"/>
        <source>The traces of this stroke could not be recomputed</source>
        <translation>No se pudieron recalcular las señales de este trazo</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Stroke %1: %2 ± %3 cm; tip %4 cm from the reference</source>
        <translation>Trazo %1: %2 ± %3 cm; punta a %4 cm de la referencia</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, heading %1°</source>
        <translation>, rumbo %1°</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>none (raw readings taken as calibrated)</source>
        <translation>ninguna (lecturas en bruto tomadas como calibradas)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>full</source>
        <translation>completo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>six-position</source>
        <translation>seis posiciones</translation>
    </message>
    <message>
        <location line="-92"/>
        <location line="+93"/>
        <source>Calibration: %1</source>
        <translation>Calibración: %1</translation>
    </message>
    <message>
        <location line="-373"/>
        <source>imu</source>
        <translation>imu</translation>
    </message>
    <message>
        <location line="+102"/>
        <source>thesis: the seed&apos;s pipeline as printed; improved: what the benchmark shows is better; imu: the error-state filter of a pointer with a gyroscope (sessions with gyro columns)</source>
        <translation>tesis: el proceso de la tesis tal como está impreso; mejorado: lo que la evaluación muestra que es mejor; imu: el filtro de estado de error de un apuntador con giróscopo (sesiones con columnas de giróscopo)</translation>
    </message>
    <message>
        <location line="+273"/>
        <source>Reading…</source>
        <translation>Leyendo…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 samples · %3 s · %4 Hz%5 · %6</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 muestras · %3 s · %4 Hz%5 · %6</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> (estimated)</source>
        <translation> (estimada)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&lt;br&gt;Calibration: %1</source>
        <translation>&lt;br&gt;Calibración: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt;: %n stroke(s), mean distance %2 cm</source>
        <translation>
            <numerusform>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt;: %n trazo, distancia media %2 cm</numerusform>
            <numerusform>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt;: %n trazos, distancia media %2 cm</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>&lt;br&gt;previous, &lt;b&gt;%1&lt;/b&gt;: %n stroke(s), mean distance %2 cm</source>
        <translation>
            <numerusform>&lt;br&gt;anterior, &lt;b&gt;%1&lt;/b&gt;: %n trazo, distancia media %2 cm</numerusform>
            <numerusform>&lt;br&gt;anterior, &lt;b&gt;%1&lt;/b&gt;: %n trazos, distancia media %2 cm</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>No results to export yet</source>
        <translation>Aún no hay resultados que exportar</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Select a stroke first</source>
        <translation>Seleccione primero un trazo</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Open a session</source>
        <translation>Abrir una sesión</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Calibration for the review</source>
        <translation>Calibración para la revisión</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export results</source>
        <translation>Exportar resultados</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>JSON (*.json);;CSV (*.csv)</source>
        <translation>JSON (*.json);;CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Export failed</source>
        <translation>Error al exportar</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>Results written to %1</source>
        <translation>Resultados escritos en %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export figures</source>
        <translation>Exportar figuras</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG picture (*.png);;PDF document (*.pdf)</source>
        <translation>Imagen PNG (*.png);;Documento PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Figures written to %1</source>
        <translation>Figuras escritas en %1</translation>
    </message>
    <message>
        <location line="-99"/>
        <source>Open a session file with “Open session…”.</source>
        <translation>Abra un archivo de sesión con «Abrir sesión…».</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>&lt;br&gt;Tip after the last stroke: %1 ± %2 cm from the reference (%n reference(s) in the file)</source>
        <translation>
            <numerusform>&lt;br&gt;Punta tras el último trazo: %1 ± %2 cm de la referencia (%n referencia en el archivo)</numerusform>
            <numerusform>&lt;br&gt;Punta tras el último trazo: %1 ± %2 cm de la referencia (%n referencias en el archivo)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>accelnav::ui::SourceMessages</name>
    <message>
        <location filename="../../ui/live/source_messages.cpp" line="+19"/>
        <source>simulated pointer</source>
        <translation>apuntador simulado</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simulated pointer (seed %1)</source>
        <translation>apuntador simulado (semilla %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simulated pointer holding calibration poses (seed %1)</source>
        <translation>apuntador simulado en las posiciones de calibración (semilla %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simulated pointer pivoting about its tip (seed %1)</source>
        <translation>apuntador simulado pivotando sobre su punta (semilla %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simulated pointer: %1 strokes done</source>
        <translation>apuntador simulado: %1 trazos hechos</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: data again</source>
        <translation>%1: de nuevo hay datos</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: no data for %2 s</source>
        <translation>%1: sin datos durante %2 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>replaying %1 at recorded speed</source>
        <translation>reproduciendo %1 a la velocidad grabada</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>replaying %1 as fast as possible</source>
        <translation>reproduciendo %1 lo más rápido posible</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>end of %1</source>
        <translation>fin de %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: cannot open: %2; retrying every %3 s</source>
        <translation>%1: no se puede abrir: %2; se reintenta cada %3 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: cannot open: %2</source>
        <translation>%1: no se puede abrir: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: cannot open</source>
        <translation>%1: no se puede abrir</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: open at %2 baud, starting the ZSTAR3 session</source>
        <translation>%1: abierto a %2 baudios, iniciando la sesión ZSTAR3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: ZSTAR3 burst mode on</source>
        <translation>%1: modo ráfaga de ZSTAR3 activado</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: line protocol at %2 baud</source>
        <translation>%1: protocolo de líneas a %2 baudios</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: link lost (%2); retrying every %3 s</source>
        <translation>%1: enlace perdido (%2); se reintenta cada %3 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>recording not started: %1</source>
        <translation>grabación no iniciada: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>raw byte recording stopped: %1</source>
        <translation>grabación de bytes en bruto detenida: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>recording stopped: %1</source>
        <translation>grabación detenida: %1</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::SourcePanel</name>
    <message>
        <location filename="../../ui/live/source_panel.cpp" line="+28"/>
        <source>6-axis pointer (gyroscope)</source>
        <translation>apuntador de 6 ejes (giroscopio)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>real time</source>
        <translation>tiempo real</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+135"/>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <location line="-131"/>
        <source>Source:</source>
        <translation>Fuente:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulated pointer</source>
        <translation>Apuntador simulado</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial port</source>
        <translation>Puerto serie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Replay file</source>
        <translation>Reproducir archivo</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>seed</source>
        <translation>semilla</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The simulated device and its strokes follow from the seed</source>
        <translation>El dispositivo simulado y sus trazos dependen de la semilla</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A simulated pointer with an accelerometer and a gyroscope at 200 Hz, its tip a few centimetres from the sensor; it turns while drawing and about its tip between strokes</source>
        <translation>Un apuntador simulado con acelerómetro y giroscopio a 200 Hz, con la punta a unos centímetros del sensor; gira mientras traza y alrededor de su punta entre trazos</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Serial device; a path such as /dev/ttyACM0 or a symbolic link may be typed</source>
        <translation>Dispositivo serie; se puede escribir una ruta como /dev/ttyACM0 o un enlace simbólico</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Refresh the list of serial ports</source>
        <translation>Actualizar la lista de puertos serie</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ZSTAR3 burst</source>
        <translation>ZSTAR3 ráfaga</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Line protocol</source>
        <translation>Protocolo de líneas</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>default baud</source>
        <translation>baudios por defecto</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Baud rate; the default is 38400 for the ZSTAR3 and 115200 for the line protocol</source>
        <translation>Velocidad en baudios; por defecto 38400 para el ZSTAR3 y 115200 para el protocolo de líneas</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>session file (.csv)</source>
        <translation>archivo de sesión (.csv)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Choose a session file to replay</source>
        <translation>Elegir un archivo de sesión para reproducir</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Replay at the recorded speed; unchecked: as fast as possible</source>
        <translation>Reproducir a la velocidad grabada; desmarcado: lo más rápido posible</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Replay a session</source>
        <translation>Reproducir una sesión</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::StrokeReadout</name>
    <message>
        <location filename="../../ui/live/stroke_readout.cpp" line="+45"/>
        <source>Stroke %1</source>
        <translation>Trazo %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 ± %2 cm</source>
        <translation>%1 ± %2 cm</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 s · tilt change %2° · path %3 cm</source>
        <translation>%1 s · cambio de inclinación %2° · recorrido %3 cm</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Stroke %1 — measuring…</source>
        <translation>Trazo %1 — midiendo…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>provisional, the compensated value follows when the button is released</source>
        <translation>provisional, el valor compensado llega al soltar el botón</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Last stroke</source>
        <translation>Último trazo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>hold the button while drawing a stroke</source>
        <translation>mantenga pulsado el botón mientras traza</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::StrokeTableModel</name>
    <message>
        <location filename="../../ui/widgets/stroke_table_model.cpp" line="+168"/>
        <source>Start of the motion, seconds since the source started (t1)</source>
        <translation>Inicio del movimiento, segundos desde que arrancó la fuente (t1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>1σ uncertainty of the distance from the error model</source>
        <translation>Incertidumbre 1σ de la distancia según el modelo de error</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle between the gravity directions before and after the stroke</source>
        <translation>Ángulo entre las direcciones de la gravedad antes y después del trazo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The same stroke in the previous run</source>
        <translation>El mismo trazo en el procesado anterior</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>#</source>
        <translation>n.º</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time</source>
        <translation>Tiempo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration (s)</source>
        <translation>Duración (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance (cm)</source>
        <translation>Distancia (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>± (cm)</source>
        <translation>± (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous (cm)</source>
        <translation>Anterior (cm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 (cm)</source>
        <translation>%1 (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Δ (cm)</source>
        <translation>Δ (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tilt change (°)</source>
        <translation>Cambio de inclinación (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warnings</source>
        <translation>Avisos</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>Length of the net displacement Pn(t2)</source>
        <translation>Longitud del desplazamiento neto Pn(t2)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::TrajectoryView</name>
    <message>
        <location filename="../../ui/widgets/trajectory_view.cpp" line="+50"/>
        <source>Trajectory (Pnx against Pny)</source>
        <translation>Trayectoria (Pnx contra Pny)</translation>
    </message>
    <message>
        <location filename="../../ui/widgets/plot_style.cpp" line="+121"/>
        <source>Pnx (cm)</source>
        <translation>Pnx (cm)</translation>
    </message>
    <message>
        <location filename="../../ui/widgets/chained_path_view.cpp" line="-75"/>
        <location filename="../../ui/widgets/plot_style.cpp" line="+1"/>
        <source>Pny (cm)</source>
        <translation>Pny (cm)</translation>
    </message>
    <message>
        <location filename="../../ui/widgets/trajectory_view.cpp" line="+2"/>
        <source>provisional</source>
        <translation>provisional</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+94"/>
        <source>compensated path</source>
        <translation>trayectoria compensada</translation>
    </message>
    <message>
        <location line="-92"/>
        <source>previous</source>
        <translation>anterior</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>start</source>
        <translation>inicio</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>end</source>
        <translation>final</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+121"/>
        <source>no stroke yet</source>
        <translation>aún no hay trazos</translation>
    </message>
    <message>
        <location line="-64"/>
        <source>Stroke %1 — measuring… %2 cm</source>
        <translation>Trazo %1 — midiendo… %2 cm</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Stroke %1: %2 ± %3 cm</source>
        <translation>Trazo %1: %2 ± %3 cm</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>tip since the reference</source>
        <translation>punta desde la referencia</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: %2 cm</source>
        <translation>%1: %2 cm</translation>
    </message>
</context>
</TS>
