<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>StrokeWarnings</name>
    <message>
        <source>moved during rest</source>
        <translation>movido en reposo</translation>
    </message>
    <message>
        <source>saturated</source>
        <translation>saturado</translation>
    </message>
    <message>
        <source>short rest</source>
        <translation>reposo corto</translation>
    </message>
    <message>
        <source>dropped samples</source>
        <translation>muestras perdidas</translation>
    </message>
    <message>
        <source>near resolution</source>
        <translation>cerca de la resolución</translation>
    </message>
    <message>
        <source>not refined</source>
        <translation>sin refinar</translation>
    </message>
    <message>
        <source>large tilt change</source>
        <translation>gran cambio de inclinación</translation>
    </message>
    <message>
        <source>truncated</source>
        <translation>truncado</translation>
    </message>
    <message>
        <source>The pointer moved while it should have been still before or after the stroke; tilt and gravity are less certain.</source>
        <translation>El apuntador se movió cuando debía estar quieto antes o después del trazo; la inclinación y la gravedad son menos seguras.</translation>
    </message>
    <message>
        <source>The acceleration reached the end of the sensor's range during the stroke.</source>
        <translation>La aceleración llegó al límite del rango del sensor durante el trazo.</translation>
    </message>
    <message>
        <source>The still time before or after the stroke was too short to measure the tilt well.</source>
        <translation>El tiempo quieto antes o después del trazo fue demasiado corto para medir bien la inclinación.</translation>
    </message>
    <message>
        <source>Samples were lost during the stroke; the distance may be wrong.</source>
        <translation>Se perdieron muestras durante el trazo; la distancia puede ser errónea.</translation>
    </message>
    <message>
        <source>Part of the motion may be below what the sensor can resolve.</source>
        <translation>Parte del movimiento puede estar por debajo de lo que el sensor puede resolver.</translation>
    </message>
    <message>
        <source>The start and end of the motion could not be found in the data; the button times were used.</source>
        <translation>No se encontraron en los datos el inicio y el final del movimiento; se usaron los tiempos del botón.</translation>
    </message>
    <message>
        <source>The pointer tilted by more than 5° during the stroke; gravity leaks into the distance.</source>
        <translation>El apuntador se inclinó más de 5° durante el trazo; la gravedad se filtra en la distancia.</translation>
    </message>
    <message>
        <source>The data ended before the rest after the stroke was complete.</source>
        <translation>Los datos terminaron antes de completarse el reposo posterior al trazo.</translation>
    </message>
</context>
<context>
    <name>accelnav::report::PdfReport</name>
    <message>
        <source>accelnav experiment report</source>
        <translation>informe de experimento de accelnav</translation>
    </message>
    <message>
        <source>Accuracy of the stroke length on recorded sessions, as the seed's chapter 4 reports it: Appendix A, Tables 4.2–4.3, Figures 4.10–4.11</source>
        <translation>Exactitud de la longitud de los trazos en sesiones grabadas, como la presenta el capítulo 4 de la tesis: Anexo A, tablas 4.2–4.3, figuras 4.10–4.11</translation>
    </message>
    <message>
        <source>Made on %1</source>
        <translation>Generado el %1</translation>
    </message>
    <message>
        <source>Data set</source>
        <translation>Datos</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Calibración</translation>
    </message>
    <message>
        <source>Configurations</source>
        <translation>Configuraciones</translation>
    </message>
    <message>
        <source>Not in the statistics</source>
        <translation>Fuera de la estadística</translation>
    </message>
    <message>
        <source>Table 4.3 — distance error per configuration</source>
        <translation>Tabla 4.3 — error de la distancia por configuración</translation>
    </message>
    <message>
        <source>Errors in cm; shares of strokes in %. σ: the stated uncertainty of each stroke.</source>
        <translation>Errores en cm; proporciones de trazos en %. σ: la incertidumbre declarada de cada trazo.</translation>
    </message>
    <message>
        <source>Table 4.2 — averages of the strokes</source>
        <translation>Tabla 4.2 — promedios de los trazos</translation>
    </message>
    <message>
        <source>Figures 4.10 and 4.11 — %1</source>
        <translation>Figuras 4.10 y 4.11 — %1</translation>
    </message>
    <message>
        <source>%1 strokes; RMS error %2 cm, mean %3 cm, median %4 cm, max %5 cm; %6 % under 1 cm.</source>
        <translation>%1 trazos; error RMS %2 cm, medio %3 cm, mediana %4 cm, máximo %5 cm; %6 % bajo 1 cm.</translation>
    </message>
    <message>
        <source>Appendix A — the strokes of the best configuration, %1</source>
        <translation>Anexo A — los trazos de la mejor configuración, %1</translation>
    </message>
    <message>
        <source>Strokes %1–%2 of %3. Acceleration along the stroke, gravity removed, before ZVC.</source>
        <translation>Trazos %1–%2 de %3. Aceleración a lo largo del trazo, sin gravedad, antes de la ZVC.</translation>
    </message>
    <message>
        <source>%1 sessions read (%2 samples, %3 min of recording), %4 skipped.</source>
        <translation>%1 sesiones leídas (%2 muestras, %3 min de grabación), %4 omitidas.</translation>
    </message>
    <message>
        <source>  … and %1 more</source>
        <translation>  … y %1 más</translation>
    </message>
    <message>
        <source>Truth: every stroke is %1 cm long.</source>
        <translation>Referencia: cada trazo mide %1 cm.</translation>
    </message>
    <message>
        <source>Truth: a ground-truth file per session from %1, strokes matched by %2.</source>
        <translation>Referencia: un archivo de referencia por sesión de %1, trazos emparejados por %2.</translation>
    </message>
    <message>
        <source>order</source>
        <translation>orden</translation>
    </message>
    <message>
        <source>time</source>
        <translation>tiempo</translation>
    </message>
    <message>
        <source>None: the raw readings were taken as calibrated.</source>
        <translation>Ninguna: las lecturas en bruto se tomaron como calibradas.</translation>
    </message>
    <message>
        <source>%1
Model %2, device %3, made %4, residual %5 mg.</source>
        <translation>%1
Modelo %2, dispositivo %3, creada %4, residuo %5 mg.</translation>
    </message>
    <message>
        <source>not named</source>
        <translation>sin nombre</translation>
    </message>
    <message>
        <source>at an unknown time</source>
        <translation>en fecha desconocida</translation>
    </message>
    <message>
        <source>the seed's own Appendix A (150 recorded strokes of 3 cm)</source>
        <translation>el propio Anexo A de la tesis (150 trazos grabados de 3 cm)</translation>
    </message>
    <message>
        <source>Best (lowest RMS error): %1</source>
        <translation>Mejor (menor error RMS): %1</translation>
    </message>
    <message>
        <source>Skipped: %1</source>
        <translation>Omitida: %1</translation>
    </message>
    <message>
        <source>%1 strokes or sessions found no partner in the truth (listed in the JSON and CSV report).</source>
        <translation>%1 trazos o sesiones sin pareja en la referencia (listados en el informe JSON y CSV).</translation>
    </message>
    <message>
        <source>About the seed's rows</source>
        <translation>Sobre las filas de la tesis</translation>
    </message>
    <message>
        <source>thesis-appendix-a is computed here from the appendix's 150 rows; its errors are against the nominal 3 cm and it states no uncertainty.</source>
        <translation>thesis-appendix-a se calcula aquí a partir de las 150 filas del anexo; sus errores son respecto a los 3 cm nominales y no declara incertidumbre.</translation>
    </message>
    <message>
        <source>configuration</source>
        <translation>configuración</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <source>median</source>
        <translation>mediana</translation>
    </message>
    <message>
        <source>std</source>
        <translation>desv.</translation>
    </message>
    <message>
        <source>min</source>
        <translation>mín.</translation>
    </message>
    <message>
        <source>max</source>
        <translation>máx.</translation>
    </message>
    <message>
        <source>signed</source>
        <translation>con signo</translation>
    </message>
    <message>
        <source>&lt;0.5</source>
        <translation>&lt;0,5</translation>
    </message>
    <message>
        <source>&lt;1</source>
        <translation>&lt;1</translation>
    </message>
    <message>
        <source>≤1σ</source>
        <translation>≤1σ</translation>
    </message>
    <message>
        <source>≤2σ</source>
        <translation>≤2σ</translation>
    </message>
    <message>
        <source>thesis Table 4.3 (printed)</source>
        <translation>tesis, tabla 4.3 (impresa)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <source>mean accel. (cm/s²)</source>
        <translation>acel. media (cm/s²)</translation>
    </message>
    <message>
        <source>std accel. (cm/s²)</source>
        <translation>desv. acel. (cm/s²)</translation>
    </message>
    <message>
        <source>distance (cm)</source>
        <translation>distancia (cm)</translation>
    </message>
    <message>
        <source>thesis Table 4.2 (printed)</source>
        <translation>tesis, tabla 4.2 (impresa)</translation>
    </message>
    <message>
        <source>#</source>
        <translation>n.º</translation>
    </message>
    <message>
        <source>session</source>
        <translation>sesión</translation>
    </message>
    <message>
        <source>stroke</source>
        <translation>trazo</translation>
    </message>
    <message>
        <source>mean (cm/s²)</source>
        <translation>media (cm/s²)</translation>
    </message>
    <message>
        <source>std (cm/s²)</source>
        <translation>desv. (cm/s²)</translation>
    </message>
    <message>
        <source>error (cm)</source>
        <translation>error (cm)</translation>
    </message>
    <message>
        <source>± (cm)</source>
        <translation>± (cm)</translation>
    </message>
    <message>
        <source>Figure 4.10 — histogram of the distance error (bins of %1 cm)</source>
        <translation>Figura 4.10 — histograma del error de la distancia (clases de %1 cm)</translation>
    </message>
    <message>
        <source>distance error (cm)</source>
        <translation>error de la distancia (cm)</translation>
    </message>
    <message>
        <source>strokes</source>
        <translation>trazos</translation>
    </message>
    <message>
        <source>Figure 4.11 — distance error of each stroke, with the RMS error</source>
        <translation>Figura 4.11 — error de la distancia de cada trazo, con el error RMS</translation>
    </message>
    <message>
        <source>error of the stroke</source>
        <translation>error del trazo</translation>
    </message>
    <message>
        <source>RMS error = %1 cm</source>
        <translation>error RMS = %1 cm</translation>
    </message>
    <message>
        <source>accelnav experiment report — page %1 of %2</source>
        <translation>informe de experimento de accelnav — página %1 de %2</translation>
    </message>
</context>
<context>
    <name>accelnav::report::ThesisAppendix</name>
    <message>
        <source>The seed's Table 4.3 as printed (RMS %1 cm, mean %2, max %3, min %4, %5 % under 1 cm) is not what its own Appendix A gives: the %6 appendix rows give RMS %7 cm, mean %8, max %9, min %10 and %11 % under 1 cm. %12 appendix errors exceed the printed maximum, so the printed table was computed from another set of strokes than the appendix lists (the appendix also repeats some rows verbatim). Table 4.2's mean motion time, %13 s, agrees with the appendix's %14 s.</source>
        <translation>La tabla 4.3 de la tesis tal como se imprimió (RMS %1 cm, media %2, máx. %3, mín. %4, %5 % bajo 1 cm) no es lo que da su propio Anexo A: las %6 filas del anexo dan RMS %7 cm, media %8, máx. %9, mín. %10 y %11 % bajo 1 cm. %12 errores del anexo superan el máximo impreso, así que la tabla impresa se calculó con otro conjunto de trazos que el que lista el anexo (el anexo además repite algunas filas tal cual). El tiempo medio de movimiento de la tabla 4.2, %13 s, coincide con el del anexo, %14 s.</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationCheckPage</name>
    <message>
        <source>Check: |a| must read 1 g</source>
        <translation>Comprobación: |a| debe marcar 1 g</translation>
    </message>
    <message>
        <source>The new calibration is active. Hold the pointer still in a few orientations, tilted ones too: each should read 1 g within %1 mg.</source>
        <translation>La nueva calibración está activa. Mantenga quieto el apuntador en varias orientaciones, también inclinadas: cada una debe marcar 1 g con un margen de %1 mg.</translation>
    </message>
    <message>
        <source>Orientations checked</source>
        <translation>Orientaciones comprobadas</translation>
    </message>
    <message>
        <source>waiting for samples</source>
        <translation>esperando muestras</translation>
    </message>
    <message>
        <source>%1 %2: |a| = %3 g (%4 mg)</source>
        <translation>%1 %2: |a| = %3 g (%4 mg)</translation>
    </message>
    <message>
        <source>tilted</source>
        <translation>inclinada</translation>
    </message>
    <message>
        <source>%1 up</source>
        <translation>%1 hacia arriba</translation>
    </message>
    <message>
        <source>|a| = %1 g</source>
        <translation>|a| = %1 g</translation>
    </message>
    <message>
        <source>%1 mg from 1 g</source>
        <translation>%1 mg respecto a 1 g</translation>
    </message>
    <message>
        <source>moving: hold the pointer still to read it</source>
        <translation>en movimiento: mantenga quieto el apuntador para leerlo</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationIntroPage</name>
    <message>
        <source>Six-position (seed §2.2.3): bias and scale per axis from the six axis poses</source>
        <translation>Seis posiciones (tesis §2.2.3): sesgo y escala por eje a partir de las seis posiciones de los ejes</translation>
    </message>
    <message>
        <source>Full model: bias, scale and cross-axis misalignment; nine or more poses, the six axes and tilted ones between them</source>
        <translation>Modelo completo: sesgo, escala y desalineación entre ejes; nueve o más posiciones, los seis ejes y otras inclinadas entre ellos</translation>
    </message>
    <message>
        <source>Calibrate the accelerometer</source>
        <translation>Calibrar el acelerómetro</translation>
    </message>
    <message>
        <source>Gravity is the reference: held still, the sensor must read exactly 1 g.</source>
        <translation>La gravedad es la referencia: en reposo, el sensor debe marcar exactamente 1 g.</translation>
    </message>
    <message>
        <source>&lt;p&gt;You will hold the pointer still in six orientations, each with one axis of the sensor straight up (x+, x−, y+, y−, z+, z−), in any order. Rest it against a firm surface such as a box or the edge of a table: the pose is recognised by itself and taken once it has been still for the hold time.&lt;/p&gt;&lt;p&gt;Then the wizard fits the calibration, shows its residual and verdict, saves it and makes it the active calibration, and finally lets you check that the pointer reads 1 g in any orientation.&lt;/p&gt;&lt;p&gt;The calibration works on raw readings: the active calibration is not applied while calibrating.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Mantendrá quieto el apuntador en seis orientaciones, cada una con un eje del sensor hacia arriba (x+, x−, y+, y−, z+, z−), en cualquier orden. Apóyelo en una superficie firme, como una caja o el borde de una mesa: la posición se reconoce sola y se toma cuando ha estado quieta durante el tiempo de espera.&lt;/p&gt;&lt;p&gt;Después el asistente ajusta la calibración, muestra su residuo y su veredicto, la guarda y la convierte en la calibración activa, y por último le permite comprobar que el apuntador marca 1 g en cualquier orientación.&lt;/p&gt;&lt;p&gt;La calibración trabaja sobre lecturas en bruto: la calibración activa no se aplica mientras se calibra.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modelo</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Hold each pose still for</source>
        <translation>Mantener quieta cada posición durante</translation>
    </message>
    <message>
        <source>Samples from</source>
        <translation>Muestras de</translation>
    </message>
    <message>
        <source>Replay a calibration recording…</source>
        <translation>Reproducir una grabación de calibración…</translation>
    </message>
    <message>
        <source>No pointer at hand: replay a recorded calibration session as the source</source>
        <translation>Sin apuntador a mano: reproducir como fuente una sesión de calibración grabada</translation>
    </message>
    <message>
        <source>Replay a calibration recording</source>
        <translation>Reproducir una grabación de calibración</translation>
    </message>
    <message>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>an unknown device</source>
        <translation>un dispositivo desconocido</translation>
    </message>
    <message>
        <source>%1 — receiving</source>
        <translation>%1 — recibiendo</translation>
    </message>
    <message>
        <source>%1 — no samples yet: connect a source in the main window</source>
        <translation>%1 — aún sin muestras: conecte una fuente en la ventana principal</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationPosesPage</name>
    <message>
        <source>Retake</source>
        <translation>Repetir</translation>
    </message>
    <message>
        <source>Hold the pointer still in each pose</source>
        <translation>Mantenga quieto el apuntador en cada posición</translation>
    </message>
    <message>
        <source>Any order. A pose is taken after it has been still for the hold time; keep holding to refine it.</source>
        <translation>En cualquier orden. Una posición se toma tras estar quieta el tiempo de espera; siga quieto para afinarla.</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Ahora</translation>
    </message>
    <message>
        <source>Stillness</source>
        <translation>Quietud</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Espera</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Mensajes</translation>
    </message>
    <message>
        <source>Forget the chosen pose and take it again</source>
        <translation>Descartar la posición elegida y tomarla de nuevo</translation>
    </message>
    <message>
        <source>no samples yet</source>
        <translation>aún sin muestras</translation>
    </message>
    <message>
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
        <source>%1 up, %2° off</source>
        <translation>%1 hacia arriba, a %2°</translation>
    </message>
    <message>
        <source>between axes (%1° from %2)</source>
        <translation>entre ejes (a %1° de %2)</translation>
    </message>
    <message>
        <source>%1 mg</source>
        <translation>%1 mg</translation>
    </message>
    <message>
        <source>%1: refining</source>
        <translation>%1: afinando</translation>
    </message>
    <message>
        <source>%1: %p%</source>
        <translation>%1: %p%</translation>
    </message>
    <message>
        <source>std %1 mg · residual %2 mg</source>
        <translation>desv. %1 mg · residuo %2 mg</translation>
    </message>
    <message>
        <source>std %1 mg · |raw| %2 g</source>
        <translation>desv. %1 mg · |bruto| %2 g</translation>
    </message>
    <message>
        <source>holding…</source>
        <translation>manteniendo…</translation>
    </message>
    <message>
        <source>hold still</source>
        <translation>manténgalo quieto</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>pendiente</translation>
    </message>
    <message>
        <source>Tilted poses: %1 (the full model needs %2 poses in all)</source>
        <translation>Posiciones inclinadas: %1 (el modelo completo necesita %2 posiciones en total)</translation>
    </message>
    <message>
        <source>All poses taken: press Next to fit the calibration.</source>
        <translation>Todas las posiciones tomadas: pulse Siguiente para ajustar la calibración.</translation>
    </message>
    <message>
        <source>%1 removed: hold it again to retake it.</source>
        <translation>%1 descartada: manténgala de nuevo para repetirla.</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationResultPage</name>
    <message>
        <source>Make it the active calibration</source>
        <translation>Convertirla en la calibración activa</translation>
    </message>
    <message>
        <source>The calibration</source>
        <translation>La calibración</translation>
    </message>
    <message>
        <source>Fitted so that every still pose reads 1 g. Check the verdict, then save it.</source>
        <translation>Ajustada para que cada posición en reposo marque 1 g. Revise el veredicto y guárdela.</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Posición</translation>
    </message>
    <message>
        <source>mean x (g)</source>
        <translation>media x (g)</translation>
    </message>
    <message>
        <source>mean y (g)</source>
        <translation>media y (g)</translation>
    </message>
    <message>
        <source>mean z (g)</source>
        <translation>media z (g)</translation>
    </message>
    <message>
        <source>noise (mg)</source>
        <translation>ruido (mg)</translation>
    </message>
    <message>
        <source>still (s)</source>
        <translation>quieta (s)</translation>
    </message>
    <message>
        <source>residual (mg)</source>
        <translation>residuo (mg)</translation>
    </message>
    <message>
        <source>Save as</source>
        <translation>Guardar como</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Save and check &gt;</source>
        <translation>Guardar y comprobar &gt;</translation>
    </message>
    <message>
        <source>✓ Accepted — RMS residual %1 mg</source>
        <translation>✓ Aceptada — residuo RMS %1 mg</translation>
    </message>
    <message>
        <source>✗ Refused — go back and retake the poses named below</source>
        <translation>✗ Rechazada — vuelva atrás y repita las posiciones indicadas abajo</translation>
    </message>
    <message>
        <source>model</source>
        <translation>modelo</translation>
    </message>
    <message>
        <source>full (matrix · (raw − bias))</source>
        <translation>completo (matriz · (bruto − sesgo))</translation>
    </message>
    <message>
        <source>six-position ((raw − bias) / scale)</source>
        <translation>seis posiciones ((bruto − sesgo) / escala)</translation>
    </message>
    <message>
        <source>bias (g)</source>
        <translation>sesgo (g)</translation>
    </message>
    <message>
        <source>scale (g/g)</source>
        <translation>escala (g/g)</translation>
    </message>
    <message>
        <source>matrix</source>
        <translation>matriz</translation>
    </message>
    <message>
        <source>misalignment (°)</source>
        <translation>desalineación (°)</translation>
    </message>
    <message>
        <source>RMS residual</source>
        <translation>residuo RMS</translation>
    </message>
    <message>
        <source>%1 mg</source>
        <translation>%1 mg</translation>
    </message>
    <message>
        <source>poses</source>
        <translation>posiciones</translation>
    </message>
    <message>
        <source>Calibration not saved</source>
        <translation>Calibración no guardada</translation>
    </message>
    <message>
        <source>Save the calibration</source>
        <translation>Guardar la calibración</translation>
    </message>
    <message>
        <source>Calibrations (*.json);;All files (*)</source>
        <translation>Calibraciones (*.json);;Todos los archivos (*)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationStatus</name>
    <message>
        <source>made for “%1”, connected: “%2”</source>
        <translation>hecha para «%1», conectado: «%2»</translation>
    </message>
    <message>
        <source>made at ±%1 g, the pointer runs at ±%2 g</source>
        <translation>hecha a ±%1 g, el apuntador trabaja a ±%2 g</translation>
    </message>
    <message>
        <source>&lt;b&gt;Calibration:&lt;/b&gt;</source>
        <translation>&lt;b&gt;Calibración:&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>Cargar…</translation>
    </message>
    <message>
        <source>Make a calibration file the active calibration</source>
        <translation>Convertir un archivo de calibración en la calibración activa</translation>
    </message>
    <message>
        <source>Calibrate…</source>
        <translation>Calibrar…</translation>
    </message>
    <message>
        <source>Open the calibration wizard: six still poses</source>
        <translation>Abrir el asistente de calibración: seis posiciones en reposo</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <source>⚠ No calibration: raw readings are taken as calibrated</source>
        <translation>⚠ Sin calibración: las lecturas en bruto se toman como calibradas</translation>
    </message>
    <message>
        <source>full model</source>
        <translation>modelo completo</translation>
    </message>
    <message>
        <source>six-position</source>
        <translation>seis posiciones</translation>
    </message>
    <message>
        <source>undated</source>
        <translation>sin fecha</translation>
    </message>
    <message>
        <source>unknown device</source>
        <translation>dispositivo desconocido</translation>
    </message>
    <message>
        <source>%1, %2 · %3 · ±%4 g · residual %5 mg</source>
        <translation>%1, %2 · %3 · ±%4 g · residuo %5 mg</translation>
    </message>
    <message>
        <source>⚠ Calibration %1</source>
        <translation>⚠ Calibración %1</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::CalibrationWizard</name>
    <message>
        <source>Calibration wizard</source>
        <translation>Asistente de calibración</translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation>Siguiente &gt;</translation>
    </message>
    <message>
        <source>&lt; Back</source>
        <translation>&lt; Atrás</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Terminar</translation>
    </message>
    <message>
        <source>%1 of %2 poses: add tilted poses between the axes too</source>
        <translation>%1 de %2 posiciones: añada también posiciones inclinadas entre los ejes</translation>
    </message>
    <message>
        <source>still to take: %1</source>
        <translation>faltan: %1</translation>
    </message>
    <message>
        <source>The calibration was refused; it cannot be saved.</source>
        <translation>La calibración fue rechazada; no se puede guardar.</translation>
    </message>
    <message>
        <source>%1 captured. Keep still to refine it, or turn to the next pose.</source>
        <translation>%1 tomada. Siga quieto para afinarla o gire a la siguiente posición.</translation>
    </message>
    <message>
        <source>%1 done: %2 s still, %3 mg noise.</source>
        <translation>%1 lista: %2 s quieta, %3 mg de ruido.</translation>
    </message>
    <message>
        <source>%1 done.</source>
        <translation>%1 lista.</translation>
    </message>
    <message>
        <source>%1 refused: the pointer is moving (%2 mg, at most %3 mg). Rest it against something firm.</source>
        <translation>%1 rechazada: el apuntador se mueve (%2 mg, como máximo %3 mg). Apóyelo en algo firme.</translation>
    </message>
    <message>
        <source>%1 refused: the orientation drifted by %2° while held (at most %3°).</source>
        <translation>%1 rechazada: la orientación derivó %2° mientras se mantenía (como máximo %3°).</translation>
    </message>
    <message>
        <source>%1 is captured already: turn to a pose not yet taken, or retake it.</source>
        <translation>%1 ya está tomada: gire a una posición aún no tomada, o repítala.</translation>
    </message>
    <message>
        <source>Not a calibration pose: %1° from %2 (at most %3°). Put one axis straight up.</source>
        <translation>No es una posición de calibración: a %1° de %2 (como máximo %3°). Ponga un eje hacia arriba.</translation>
    </message>
    <message>
        <source>No poses</source>
        <translation>Sin posiciones</translation>
    </message>
    <message>
        <source>Unsupported model</source>
        <translation>Modelo no admitido</translation>
    </message>
    <message>
        <source>Invalid pose</source>
        <translation>Posición no válida</translation>
    </message>
    <message>
        <source>Missing pose</source>
        <translation>Falta una posición</translation>
    </message>
    <message>
        <source>Too few poses</source>
        <translation>Muy pocas posiciones</translation>
    </message>
    <message>
        <source>Poses too alike</source>
        <translation>Posiciones demasiado parecidas</translation>
    </message>
    <message>
        <source>Fit did not converge</source>
        <translation>El ajuste no convergió</translation>
    </message>
    <message>
        <source>Pose not still</source>
        <translation>Posición no quieta</translation>
    </message>
    <message>
        <source>Axis inverted</source>
        <translation>Eje invertido</translation>
    </message>
    <message>
        <source>Implausible scale</source>
        <translation>Escala inverosímil</translation>
    </message>
    <message>
        <source>Residual too large</source>
        <translation>Residuo demasiado grande</translation>
    </message>
    <message>
        <source>Pose far from its axis</source>
        <translation>Posición lejos de su eje</translation>
    </message>
    <message>
        <source>Few spare poses</source>
        <translation>Pocas posiciones de sobra</translation>
    </message>
    <message>
        <source>Repeated pose</source>
        <translation>Posición repetida</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Detección</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ChainedPathView</name>
    <message>
        <source>Path since the reference (Pnx against Pny)</source>
        <translation>Recorrido desde la referencia (Pnx frente a Pny)</translation>
    </message>
    <message>
        <source>Pnx (cm)</source>
        <translation>Pnx (cm)</translation>
    </message>
    <message>
        <source>Pny (cm)</source>
        <translation>Pny (cm)</translation>
    </message>
    <message>
        <source>strokes</source>
        <translation>trazos</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>referencia</translation>
    </message>
    <message>
        <source>tip ± 1σ</source>
        <translation>punta ± 1σ</translation>
    </message>
    <message>
        <source>Tip x %1  y %2  z %3 cm · %4 ± %5 cm from the reference</source>
        <translation>Punta x %1  y %2  z %3 cm · %4 ± %5 cm de la referencia</translation>
    </message>
    <message>
        <source> (stroke in progress)</source>
        <translation> (trazo en curso)</translation>
    </message>
    <message numerus="yes">
        <source>%n stroke(s) since the reference</source>
        <translation><numerusform>%n trazo desde la referencia</numerusform><numerusform>%n trazos desde la referencia</numerusform></translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ExperimentReportWindow</name>
    <message>
        <source>Experiment report — accelnav</source>
        <translation>Informe de experimento — accelnav</translation>
    </message>
    <message>
        <source>&lt;b&gt;Sessions&lt;/b&gt;</source>
        <translation>&lt;b&gt;Sesiones&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Add sessions…</source>
        <translation>Añadir sesiones…</translation>
    </message>
    <message>
        <source>Add folder…</source>
        <translation>Añadir carpeta…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <source>&lt;b&gt;Calibration&lt;/b&gt;</source>
        <translation>&lt;b&gt;Calibración&lt;/b&gt;</translation>
    </message>
    <message>
        <source>none (raw readings)</source>
        <translation>ninguna (lecturas en bruto)</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Elegir…</translation>
    </message>
    <message>
        <source>&lt;b&gt;Truth&lt;/b&gt;</source>
        <translation>&lt;b&gt;Referencia&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Every stroke is</source>
        <translation>Cada trazo mide</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source>Ground-truth folder</source>
        <translation>Carpeta de referencia</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>by time</source>
        <translation>por tiempo</translation>
    </message>
    <message>
        <source>by order</source>
        <translation>por orden</translation>
    </message>
    <message>
        <source>Match strokes</source>
        <translation>Emparejar trazos</translation>
    </message>
    <message>
        <source>&lt;b&gt;Configurations&lt;/b&gt;</source>
        <translation>&lt;b&gt;Configuraciones&lt;/b&gt;</translation>
    </message>
    <message>
        <source>e.g. improved,segmentation=button</source>
        <translation>p. ej. improved,segmentation=button</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Añadir</translation>
    </message>
    <message>
        <source>Run the report</source>
        <translation>Generar el informe</translation>
    </message>
    <message>
        <source>Choose sessions, the truth and the configurations, then run the report.</source>
        <translation>Elija las sesiones, la referencia y las configuraciones, y genere el informe.</translation>
    </message>
    <message>
        <source>configuration</source>
        <translation>configuración</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>RMS (cm)</source>
        <translation>RMS (cm)</translation>
    </message>
    <message>
        <source>mean (cm)</source>
        <translation>media (cm)</translation>
    </message>
    <message>
        <source>median (cm)</source>
        <translation>mediana (cm)</translation>
    </message>
    <message>
        <source>std (cm)</source>
        <translation>desv. (cm)</translation>
    </message>
    <message>
        <source>min (cm)</source>
        <translation>mín. (cm)</translation>
    </message>
    <message>
        <source>max (cm)</source>
        <translation>máx. (cm)</translation>
    </message>
    <message>
        <source>signed (cm)</source>
        <translation>con signo (cm)</translation>
    </message>
    <message>
        <source>&lt; 0.5 cm</source>
        <translation>&lt; 0,5 cm</translation>
    </message>
    <message>
        <source>&lt; 1 cm</source>
        <translation>&lt; 1 cm</translation>
    </message>
    <message>
        <source>≤ 1σ</source>
        <translation>≤ 1σ</translation>
    </message>
    <message>
        <source>≤ 2σ</source>
        <translation>≤ 2σ</translation>
    </message>
    <message>
        <source>mean distance (cm)</source>
        <translation>distancia media (cm)</translation>
    </message>
    <message>
        <source>Figure 4.10 — error histogram</source>
        <translation>Figura 4.10 — histograma del error</translation>
    </message>
    <message>
        <source>distance error (cm)</source>
        <translation>error de la distancia (cm)</translation>
    </message>
    <message>
        <source>strokes</source>
        <translation>trazos</translation>
    </message>
    <message>
        <source>Figure 4.11 — error per stroke (click a stroke to review it)</source>
        <translation>Figura 4.11 — error por trazo (pulse un trazo para revisarlo)</translation>
    </message>
    <message>
        <source>stroke</source>
        <translation>trazo</translation>
    </message>
    <message>
        <source>#</source>
        <translation>n.º</translation>
    </message>
    <message>
        <source>session</source>
        <translation>sesión</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <source>mean accel. (cm/s²)</source>
        <translation>acel. media (cm/s²)</translation>
    </message>
    <message>
        <source>std accel. (cm/s²)</source>
        <translation>desv. acel. (cm/s²)</translation>
    </message>
    <message>
        <source>distance (cm)</source>
        <translation>distancia (cm)</translation>
    </message>
    <message>
        <source>error (cm)</source>
        <translation>error (cm)</translation>
    </message>
    <message>
        <source>± (cm)</source>
        <translation>± (cm)</translation>
    </message>
    <message>
        <source>Double-click a stroke to open it in the session review.</source>
        <translation>Haga doble clic en un trazo para abrirlo en la revisión de la sesión.</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Informe</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Generar</translation>
    </message>
    <message>
        <source>Export PDF…</source>
        <translation>Exportar PDF…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Exportar CSV…</translation>
    </message>
    <message>
        <source>Export JSON…</source>
        <translation>Exportar JSON…</translation>
    </message>
    <message>
        <source>Not a configuration: %1</source>
        <translation>No es una configuración: %1</translation>
    </message>
    <message>
        <source>Sessions for the report</source>
        <translation>Sesiones para el informe</translation>
    </message>
    <message>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>A folder of sessions</source>
        <translation>Una carpeta de sesiones</translation>
    </message>
    <message>
        <source>Calibration for the report</source>
        <translation>Calibración para el informe</translation>
    </message>
    <message>
        <source>Calibrations (*.json);;All files (*)</source>
        <translation>Calibraciones (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Calibration not loaded</source>
        <translation>Calibración no cargada</translation>
    </message>
    <message>
        <source>Folder of ground-truth files</source>
        <translation>Carpeta de archivos de referencia</translation>
    </message>
    <message>
        <source>Tick at least one configuration.</source>
        <translation>Marque al menos una configuración.</translation>
    </message>
    <message>
        <source>Processing the sessions…</source>
        <translation>Procesando las sesiones…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Processing the sessions… %1 of %2</source>
        <translation>Procesando las sesiones… %1 de %2</translation>
    </message>
    <message>
        <source>The report was cancelled.</source>
        <translation>Se canceló el informe.</translation>
    </message>
    <message>
        <source>%1 sessions read, %2 skipped, %3 strokes or sessions without a partner in the truth.</source>
        <translation>%1 sesiones leídas, %2 omitidas, %3 trazos o sesiones sin pareja en la referencia.</translation>
    </message>
    <message>
        <source>Skipped: %1</source>
        <translation>Omitida: %1</translation>
    </message>
    <message>
        <source>the lowest RMS error</source>
        <translation>el menor error RMS</translation>
    </message>
    <message>
        <source>error of the stroke</source>
        <translation>error del trazo</translation>
    </message>
    <message>
        <source>RMS error = %1 cm</source>
        <translation>error RMS = %1 cm</translation>
    </message>
    <message>
        <source>Export the report as PDF</source>
        <translation>Exportar el informe en PDF</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report not exported</source>
        <translation>Informe no exportado</translation>
    </message>
    <message>
        <source>Folder for the report's CSV tables</source>
        <translation>Carpeta para las tablas CSV del informe</translation>
    </message>
    <message>
        <source>Export the report as JSON</source>
        <translation>Exportar el informe en JSON</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::IgtlSettingsDialog</name>
    <message>
        <source>Serve the tip pose over OpenIGTLink</source>
        <translation>Servir la pose de la punta por OpenIGTLink</translation>
    </message>
    <message>
        <source>OpenIGTLink</source>
        <translation>OpenIGTLink</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Dirección</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Puerto</translation>
    </message>
    <message>
        <source>TRANSFORM rate</source>
        <translation>Frecuencia de TRANSFORM</translation>
    </message>
    <message>
        <source>3D Slicer: OpenIGTLinkIF, a client connector to this address and port; the transform is StylusTipToReference (mm), each stroke's result the text StrokeResult.</source>
        <translation>3D Slicer: OpenIGTLinkIF, un conector cliente a esta dirección y puerto; la transformación es StylusTipToReference (mm) y el resultado de cada trazo, el texto StrokeResult.</translation>
    </message>
    <message>
        <source>Not an IP address: the server will not start.</source>
        <translation>No es una dirección IP: el servidor no arrancará.</translation>
    </message>
    <message>
        <source>Only programs on this computer can connect.</source>
        <translation>Solo pueden conectarse programas de este ordenador.</translation>
    </message>
    <message>
        <source>⚠ Other computers on the network can connect and read the pointer's position.</source>
        <translation>⚠ Otros ordenadores de la red pueden conectarse y leer la posición del apuntador.</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::LivePlots</name>
    <message>
        <source>Acceleration</source>
        <translation>Aceleración</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <source>acceleration (g)</source>
        <translation>aceleración (g)</translation>
    </message>
    <message>
        <source>button held</source>
        <translation>botón pulsado</translation>
    </message>
    <message>
        <source>%1 raw</source>
        <translation>%1 bruta</translation>
    </message>
    <message>
        <source>%1 filtered</source>
        <translation>%1 filtrada</translation>
    </message>
    <message>
        <source>Roll and pitch</source>
        <translation>Roll y pitch</translation>
    </message>
    <message>
        <source>angle (°)</source>
        <translation>ángulo (°)</translation>
    </message>
    <message>
        <source>roll φ</source>
        <translation>roll φ</translation>
    </message>
    <message>
        <source>pitch θ</source>
        <translation>pitch θ</translation>
    </message>
    <message>
        <source>%1 estimate</source>
        <translation>estimación de %1</translation>
    </message>
    <message>
        <source>calibrated, filtered (g)</source>
        <translation>calibrada, filtrada (g)</translation>
    </message>
    <message>
        <source>raw (g)</source>
        <translation>bruta (g)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::MainWindow</name>
    <message>
        <source>accelnav — navigation console</source>
        <translation>accelnav — consola de navegación</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Fuente</translation>
    </message>
    <message>
        <source>● Record</source>
        <translation>● Grabar</translation>
    </message>
    <message>
        <source>Record the session to a file</source>
        <translation>Grabar la sesión en un archivo</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Calibración</translation>
    </message>
    <message>
        <source>Calibration not loaded: %1</source>
        <translation>Calibración no cargada: %1</translation>
    </message>
    <message>
        <source>not recording</source>
        <translation>sin grabar</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Replay a session…</source>
        <translation>&amp;Reproducir una sesión…</translation>
    </message>
    <message>
        <source>Re&amp;view a session…</source>
        <translation>Re&amp;visar una sesión…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Acquisition</source>
        <translation>Ad&amp;quisición</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;Conectar</translation>
    </message>
    <message>
        <source>Recording &amp;folder…</source>
        <translation>&amp;Carpeta de grabaciones…</translation>
    </message>
    <message>
        <source>Refresh serial &amp;ports</source>
        <translation>Actualizar &amp;puertos serie</translation>
    </message>
    <message>
        <source>&amp;Calibration</source>
        <translation>Ca&amp;libración</translation>
    </message>
    <message>
        <source>Calibration &amp;wizard…</source>
        <translation>&amp;Asistente de calibración…</translation>
    </message>
    <message>
        <source>&amp;Load calibration…</source>
        <translation>&amp;Cargar calibración…</translation>
    </message>
    <message>
        <source>&amp;Clear calibration</source>
        <translation>&amp;Quitar la calibración</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Filtered acceleration</source>
        <translation>Aceleración &amp;filtrada</translation>
    </message>
    <message>
        <source>Plot &amp;history</source>
        <translation>&amp;Historial de las gráficas</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>&amp;Clear strokes</source>
        <translation>&amp;Borrar los trazos</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>A&amp;justes</translation>
    </message>
    <message>
        <source>Live &amp;preset</source>
        <translation>&amp;Preajuste en vivo</translation>
    </message>
    <message>
        <source>improved (default)</source>
        <translation>mejorado (predeterminado)</translation>
    </message>
    <message>
        <source>thesis (the seed's pipeline)</source>
        <translation>tesis (el proceso de la tesis)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>System</source>
        <translation>Sistema</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Ay&amp;uda</translation>
    </message>
    <message>
        <source>&amp;About accelnav</source>
        <translation>&amp;Acerca de accelnav</translation>
    </message>
    <message>
        <source>preset: %1</source>
        <translation>preajuste: %1</translation>
    </message>
    <message>
        <source>Choose a serial port first</source>
        <translation>Elija primero un puerto serie</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: no existe el archivo</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <source>⚠ %1</source>
        <translation>⚠ %1</translation>
    </message>
    <message>
        <source>● %1 (%2 samples)</source>
        <translation>● %1 (%2 muestras)</translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation>guardado %1</translation>
    </message>
    <message>
        <source>%1: the folder cannot be created</source>
        <translation>%1: no se puede crear la carpeta</translation>
    </message>
    <message>
        <source>● %1</source>
        <translation>● %1</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>%1 samples</source>
        <translation>%1 muestras</translation>
    </message>
    <message>
        <source>%1 bad frames</source>
        <translation>%1 tramas erróneas</translation>
    </message>
    <message>
        <source>%1 dropped</source>
        <translation>%1 perdidas</translation>
    </message>
    <message>
        <source>%1 reconnects</source>
        <translation>%1 reconexiones</translation>
    </message>
    <message>
        <source>⚠ NO DATA for %1 s — check the pointer and the receiver</source>
        <translation>⚠ SIN DATOS desde hace %1 s — revise el apuntador y el receptor</translation>
    </message>
    <message>
        <source>⚠ DISCONNECTED — retrying</source>
        <translation>⚠ DESCONECTADO — reintentando</translation>
    </message>
    <message>
        <source>⚠ NO DATA for %1 s</source>
        <translation>⚠ SIN DATOS desde hace %1 s</translation>
    </message>
    <message>
        <source>Calibration saved to %1</source>
        <translation>Calibración guardada en %1</translation>
    </message>
    <message>
        <source>Load a calibration</source>
        <translation>Cargar una calibración</translation>
    </message>
    <message>
        <source>Calibrations (*.json);;All files (*)</source>
        <translation>Calibraciones (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Calibration not loaded</source>
        <translation>Calibración no cargada</translation>
    </message>
    <message>
        <source>Replay a session</source>
        <translation>Reproducir una sesión</translation>
    </message>
    <message>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Review a session</source>
        <translation>Revisar una sesión</translation>
    </message>
    <message>
        <source>Folder for recordings</source>
        <translation>Carpeta de grabaciones</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Idioma</translation>
    </message>
    <message>
        <source>The language changes the next time accelnav starts.</source>
        <translation>El idioma cambiará la próxima vez que se inicie accelnav.</translation>
    </message>
    <message>
        <source>About accelnav</source>
        <translation>Acerca de accelnav</translation>
    </message>
    <message>
        <source>&lt;h3&gt;accelnav %1&lt;/h3&gt;&lt;p&gt;Navigation console for a hand-held surgical pointer with a 3-axis MEMS accelerometer: calibration, live strokes with their length and uncertainty, and offline review.&lt;/p&gt;&lt;p&gt;After the thesis “Localizador espacial para cirugía basado en acelerometría MEMS”.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;accelnav %1&lt;/h3&gt;&lt;p&gt;Consola de navegación para un apuntador quirúrgico de mano con un acelerómetro MEMS de 3 ejes: calibración, trazos en vivo con su longitud e incertidumbre, y revisión posterior.&lt;/p&gt;&lt;p&gt;Basada en la tesis «Localizador espacial para cirugía basado en acelerometría MEMS».&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Detenido</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Conectando…</translation>
    </message>
    <message>
        <source>Connected</source>
        <translation>Conectado</translation>
    </message>
    <message>
        <source>No data</source>
        <translation>Sin datos</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Desconectado</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Terminado</translation>
    </message>
    <message>
        <source>New &amp;experiment report…</source>
        <translation>Nuevo informe de &amp;experimento…</translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation>Trazo</translation>
    </message>
    <message>
        <source>Path since reference</source>
        <translation>Recorrido desde la referencia</translation>
    </message>
    <message>
        <source>tip %1 ± %2 cm from the reference</source>
        <translation>punta a %1 ± %2 cm de la referencia</translation>
    </message>
    <message>
        <source>Reference set at %1 s: the tip is the origin</source>
        <translation>Referencia fijada en %1 s: la punta es el origen</translation>
    </message>
    <message>
        <source>Set &amp;reference</source>
        <translation>Fijar &amp;referencia</translation>
    </message>
    <message>
        <source>The tip, held still, becomes the origin of the chained position</source>
        <translation>La punta, quieta, pasa a ser el origen de la posición encadenada</translation>
    </message>
    <message>
        <source>&amp;OpenIGTLink…</source>
        <translation>&amp;OpenIGTLink…</translation>
    </message>
    <message>
        <source>OpenIGTLink off</source>
        <translation>OpenIGTLink apagado</translation>
    </message>
    <message>
        <source>OpenIGTLink: not serving</source>
        <translation>OpenIGTLink: sin servir</translation>
    </message>
    <message>
        <source>StylusTipToReference (TRANSFORM, mm) at %1 Hz and StrokeResult (STRING)</source>
        <translation>StylusTipToReference (TRANSFORM, mm) a %1 Hz y StrokeResult (STRING)</translation>
    </message>
    <message>
        <source>OpenIGTLink %1 · clients: %2</source>
        <translation>OpenIGTLink %1 · clientes: %2</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::PosePicture</name>
    <message>
        <source>%1 up</source>
        <translation>%1 arriba</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ReviewFigures</name>
    <message>
        <source>Fig. 4.1 Acceleration, calibrated</source>
        <translation>Fig. 4.1 Aceleración calibrada</translation>
    </message>
    <message>
        <source>Fig. 4.6 Velocity, uncompensated</source>
        <translation>Fig. 4.6 Velocidad no compensada</translation>
    </message>
    <message>
        <source>Fig. 4.8 Velocity, compensated</source>
        <translation>Fig. 4.8 Velocidad compensada</translation>
    </message>
    <message>
        <source>g</source>
        <translation>g</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <source>cm/s</source>
        <translation>cm/s</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <source>roll φ</source>
        <translation>roll φ</translation>
    </message>
    <message>
        <source>pitch θ</source>
        <translation>pitch θ</translation>
    </message>
    <message>
        <source>%1 estimate</source>
        <translation>estimación de %1</translation>
    </message>
    <message>
        <source>%1: the picture could not be written</source>
        <translation>%1: no se pudo escribir la imagen</translation>
    </message>
    <message>
        <source>accelnav stroke figures</source>
        <translation>figuras de trazos de accelnav</translation>
    </message>
    <message>
        <source>%1: the PDF could not be written</source>
        <translation>%1: no se pudo escribir el PDF</translation>
    </message>
    <message>
        <source>Fig. 4.2 Acceleration, filtered</source>
        <translation>Fig. 4.2 Aceleración filtrada</translation>
    </message>
    <message>
        <source>Fig. 4.3 Roll, pitch, estimate</source>
        <translation>Fig. 4.3 Roll, pitch y estimación</translation>
    </message>
    <message>
        <source>Fig. 4.4 Transformed acceleration</source>
        <translation>Fig. 4.4 Aceleración transformada</translation>
    </message>
    <message>
        <source>Fig. 4.5 Acceleration, uncompensated</source>
        <translation>Fig. 4.5 Aceleración no compensada</translation>
    </message>
    <message>
        <source>Fig. 4.7 Acceleration, compensated</source>
        <translation>Fig. 4.7 Aceleración compensada</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::ReviewJob</name>
    <message>
        <source>Reading the session</source>
        <translation>Leyendo la sesión</translation>
    </message>
    <message>
        <source>Running the pipeline</source>
        <translation>Procesando la sesión</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::SessionReviewWindow</name>
    <message>
        <source>accelnav — session review</source>
        <translation>accelnav — revisión de sesiones</translation>
    </message>
    <message>
        <source>Session not read</source>
        <translation>Sesión no leída</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>Cancelado</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Revisión</translation>
    </message>
    <message>
        <source>Open session…</source>
        <translation>Abrir sesión…</translation>
    </message>
    <message>
        <source>Calibration…</source>
        <translation>Calibración…</translation>
    </message>
    <message>
        <source> Preset </source>
        <translation> Preajuste </translation>
    </message>
    <message>
        <source>improved</source>
        <translation>mejorado</translation>
    </message>
    <message>
        <source>thesis</source>
        <translation>tesis</translation>
    </message>
    <message>
        <source>thesis: the seed's pipeline as printed; improved: what the benchmark shows is better</source>
        <translation>tesis: el proceso de la tesis tal como está impreso; mejorado: lo que la evaluación muestra que es mejor</translation>
    </message>
    <message>
        <source> Integrator </source>
        <translation> Integrador </translation>
    </message>
    <message>
        <source>preset's</source>
        <translation>del preajuste</translation>
    </message>
    <message>
        <source> Segmentation </source>
        <translation> Segmentación </translation>
    </message>
    <message>
        <source> ZVC </source>
        <translation> ZVC </translation>
    </message>
    <message>
        <source>Export results…</source>
        <translation>Exportar resultados…</translation>
    </message>
    <message>
        <source>Export figures…</source>
        <translation>Exportar figuras…</translation>
    </message>
    <message>
        <source>accelnav — %1</source>
        <translation>accelnav — %1</translation>
    </message>
    <message>
        <source>Reading the session…</source>
        <translation>Leyendo la sesión…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Running %1…</source>
        <translation>Procesando %1…</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n stroke(s) in %2 s</source>
        <translation><numerusform>%1: %n trazo en %2 s</numerusform><numerusform>%1: %n trazos en %2 s</numerusform></translation>
    </message>
    <message>
        <source>The traces of this stroke could not be recomputed</source>
        <translation>No se pudieron recalcular las señales de este trazo</translation>
    </message>
    <message>
        <source>none (raw readings taken as calibrated)</source>
        <translation>ninguna (lecturas en bruto tomadas como calibradas)</translation>
    </message>
    <message>
        <source>not used (raw readings taken as calibrated): %1</source>
        <translation>no usada (lecturas en bruto tomadas como calibradas): %1</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>full</source>
        <translation>completo</translation>
    </message>
    <message>
        <source>six-position</source>
        <translation>seis posiciones</translation>
    </message>
    <message>
        <source>Calibration: %1</source>
        <translation>Calibración: %1</translation>
    </message>
    <message>
        <source>Reading…</source>
        <translation>Leyendo…</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 samples · %3 s · %4 Hz%5 · %6</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 muestras · %3 s · %4 Hz%5 · %6</translation>
    </message>
    <message>
        <source> (estimated)</source>
        <translation> (estimada)</translation>
    </message>
    <message>
        <source>&lt;br&gt;Calibration: %1</source>
        <translation>&lt;br&gt;Calibración: %1</translation>
    </message>
    <message numerus="yes">
        <source>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt;: %n stroke(s), mean distance %2 cm</source>
        <translation><numerusform>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt;: %n trazo, distancia media %2 cm</numerusform><numerusform>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt;: %n trazos, distancia media %2 cm</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>&lt;br&gt;previous, &lt;b&gt;%1&lt;/b&gt;: %n stroke(s), mean distance %2 cm</source>
        <translation><numerusform>&lt;br&gt;anterior, &lt;b&gt;%1&lt;/b&gt;: %n trazo, distancia media %2 cm</numerusform><numerusform>&lt;br&gt;anterior, &lt;b&gt;%1&lt;/b&gt;: %n trazos, distancia media %2 cm</numerusform></translation>
    </message>
    <message>
        <source>No results to export yet</source>
        <translation>Aún no hay resultados que exportar</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Select a stroke first</source>
        <translation>Seleccione primero un trazo</translation>
    </message>
    <message>
        <source>Open a session</source>
        <translation>Abrir una sesión</translation>
    </message>
    <message>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Calibration for the review</source>
        <translation>Calibración para la revisión</translation>
    </message>
    <message>
        <source>Calibrations (*.json);;All files (*)</source>
        <translation>Calibraciones (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Calibration not read</source>
        <translation>Calibración no leída</translation>
    </message>
    <message>
        <source>Export results</source>
        <translation>Exportar resultados</translation>
    </message>
    <message>
        <source>JSON (*.json);;CSV (*.csv)</source>
        <translation>JSON (*.json);;CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Error al exportar</translation>
    </message>
    <message>
        <source>Results written to %1</source>
        <translation>Resultados escritos en %1</translation>
    </message>
    <message>
        <source>Export figures</source>
        <translation>Exportar figuras</translation>
    </message>
    <message>
        <source>PNG picture (*.png);;PDF document (*.pdf)</source>
        <translation>Imagen PNG (*.png);;Documento PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Figures written to %1</source>
        <translation>Figuras escritas en %1</translation>
    </message>
    <message>
        <source>Open a session file with “Open session…”.</source>
        <translation>Abra un archivo de sesión con «Abrir sesión…».</translation>
    </message>
    <message numerus="yes">
        <source>&lt;br&gt;Tip after the last stroke: %1 ± %2 cm from the reference (%n reference(s) in the file)</source>
        <translation><numerusform>&lt;br&gt;Punta tras el último trazo: %1 ± %2 cm de la referencia (%n referencia en el archivo)</numerusform><numerusform>&lt;br&gt;Punta tras el último trazo: %1 ± %2 cm de la referencia (%n referencias en el archivo)</numerusform></translation>
    </message>
</context>
<context>
    <name>accelnav::ui::SourcePanel</name>
    <message>
        <source>real time</source>
        <translation>tiempo real</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Fuente:</translation>
    </message>
    <message>
        <source>Simulated pointer</source>
        <translation>Apuntador simulado</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>Puerto serie</translation>
    </message>
    <message>
        <source>Replay file</source>
        <translation>Reproducir archivo</translation>
    </message>
    <message>
        <source>seed</source>
        <translation>semilla</translation>
    </message>
    <message>
        <source>The simulated device and its strokes follow from the seed</source>
        <translation>El dispositivo simulado y sus trazos dependen de la semilla</translation>
    </message>
    <message>
        <source>Serial device; a path such as /dev/ttyACM0 or a symbolic link may be typed</source>
        <translation>Dispositivo serie; se puede escribir una ruta como /dev/ttyACM0 o un enlace simbólico</translation>
    </message>
    <message>
        <source>Refresh the list of serial ports</source>
        <translation>Actualizar la lista de puertos serie</translation>
    </message>
    <message>
        <source>ZSTAR3 burst</source>
        <translation>ZSTAR3 ráfaga</translation>
    </message>
    <message>
        <source>Line protocol</source>
        <translation>Protocolo de líneas</translation>
    </message>
    <message>
        <source>default baud</source>
        <translation>baudios por defecto</translation>
    </message>
    <message>
        <source>Baud rate; the default is 38400 for the ZSTAR3 and 115200 for the line protocol</source>
        <translation>Velocidad en baudios; por defecto 38400 para el ZSTAR3 y 115200 para el protocolo de líneas</translation>
    </message>
    <message>
        <source>session file (.csv)</source>
        <translation>archivo de sesión (.csv)</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose a session file to replay</source>
        <translation>Elegir un archivo de sesión para reproducir</translation>
    </message>
    <message>
        <source>Replay at the recorded speed; unchecked: as fast as possible</source>
        <translation>Reproducir a la velocidad grabada; desmarcado: lo más rápido posible</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <source>Replay a session</source>
        <translation>Reproducir una sesión</translation>
    </message>
    <message>
        <source>Sessions (*.csv);;All files (*)</source>
        <translation>Sesiones (*.csv);;Todos los archivos (*)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::StrokeReadout</name>
    <message>
        <source>Stroke %1</source>
        <translation>Trazo %1</translation>
    </message>
    <message>
        <source>%1 ± %2 cm</source>
        <translation>%1 ± %2 cm</translation>
    </message>
    <message>
        <source>%1 s · tilt change %2° · path %3 cm</source>
        <translation>%1 s · cambio de inclinación %2° · recorrido %3 cm</translation>
    </message>
    <message>
        <source>Stroke %1 — measuring…</source>
        <translation>Trazo %1 — midiendo…</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>provisional, the compensated value follows when the button is released</source>
        <translation>provisional, el valor compensado llega al soltar el botón</translation>
    </message>
    <message>
        <source>Last stroke</source>
        <translation>Último trazo</translation>
    </message>
    <message>
        <source>hold the button while drawing a stroke</source>
        <translation>mantenga pulsado el botón mientras traza</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::StrokeTableModel</name>
    <message>
        <source>Start of the motion, seconds since the source started (t1)</source>
        <translation>Inicio del movimiento, segundos desde que arrancó la fuente (t1)</translation>
    </message>
    <message>
        <source>1σ uncertainty of the distance from the error model</source>
        <translation>Incertidumbre 1σ de la distancia según el modelo de error</translation>
    </message>
    <message>
        <source>Angle between the gravity directions before and after the stroke</source>
        <translation>Ángulo entre las direcciones de la gravedad antes y después del trazo</translation>
    </message>
    <message>
        <source>The same stroke in the previous run</source>
        <translation>El mismo trazo en el procesado anterior</translation>
    </message>
    <message>
        <source>#</source>
        <translation>n.º</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Tiempo</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Duración (s)</translation>
    </message>
    <message>
        <source>Distance (cm)</source>
        <translation>Distancia (cm)</translation>
    </message>
    <message>
        <source>± (cm)</source>
        <translation>± (cm)</translation>
    </message>
    <message>
        <source>Previous (cm)</source>
        <translation>Anterior (cm)</translation>
    </message>
    <message>
        <source>%1 (cm)</source>
        <translation>%1 (cm)</translation>
    </message>
    <message>
        <source>Δ (cm)</source>
        <translation>Δ (cm)</translation>
    </message>
    <message>
        <source>Tilt change (°)</source>
        <translation>Cambio de inclinación (°)</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avisos</translation>
    </message>
    <message>
        <source>Length of the net displacement Pn(t2)</source>
        <translation>Longitud del desplazamiento neto Pn(t2)</translation>
    </message>
</context>
<context>
    <name>accelnav::ui::TrajectoryView</name>
    <message>
        <source>Trajectory (Pnx against Pny)</source>
        <translation>Trayectoria (Pnx contra Pny)</translation>
    </message>
    <message>
        <source>Pnx (cm)</source>
        <translation>Pnx (cm)</translation>
    </message>
    <message>
        <source>Pny (cm)</source>
        <translation>Pny (cm)</translation>
    </message>
    <message>
        <source>provisional</source>
        <translation>provisional</translation>
    </message>
    <message>
        <source>compensated path</source>
        <translation>trayectoria compensada</translation>
    </message>
    <message>
        <source>previous</source>
        <translation>anterior</translation>
    </message>
    <message>
        <source>start</source>
        <translation>inicio</translation>
    </message>
    <message>
        <source>end</source>
        <translation>final</translation>
    </message>
    <message>
        <source>no stroke yet</source>
        <translation>aún no hay trazos</translation>
    </message>
    <message>
        <source>Stroke %1 — measuring… %2 cm</source>
        <translation>Trazo %1 — midiendo… %2 cm</translation>
    </message>
    <message>
        <source>Stroke %1: %2 ± %3 cm</source>
        <translation>Trazo %1: %2 ± %3 cm</translation>
    </message>
    <message>
        <source>%1: %2 cm</source>
        <translation>%1: %2 cm</translation>
    </message>
</context>
</TS>
