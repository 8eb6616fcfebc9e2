<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>ColorMap</name>
    <message>
        <source>Turbo</source>
        <translation>Turbo</translation>
    </message>
    <message>
        <source>Viridis</source>
        <translation>Viridis</translation>
    </message>
    <message>
        <source>Grey</source>
        <translation>Grau</translation>
    </message>
    <message>
        <source>Diverging</source>
        <translation>Divergierend</translation>
    </message>
</context>
<context>
    <name>HistogramDialog</name>
    <message>
        <source>raw</source>
        <translation>roh</translation>
    </message>
    <message>
        <source>ground truth</source>
        <translation>Ground Truth</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>korrigiert</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>pending</source>
        <translation>offen</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>angenommen</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>abgelehnt</translation>
    </message>
    <message>
        <source>flagged</source>
        <translation>markiert</translation>
    </message>
    <message>
        <source>Synthesizing the sample recording...</source>
        <translation>Beispielaufnahme wird erzeugt...</translation>
    </message>
    <message>
        <source>tofmpi studio</source>
        <translation>tofmpi studio</translation>
    </message>
</context>
<context>
    <name>ReviewCommands</name>
    <message>
        <source>frame %1</source>
        <translation>Bild %1</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>accept</source>
        <translation>annehmen</translation>
    </message>
    <message>
        <source>reject</source>
        <translation>ablehnen</translation>
    </message>
    <message>
        <source>flag</source>
        <translation>markieren</translation>
    </message>
    <message>
        <source>note</source>
        <translation>Notiz</translation>
    </message>
    <message>
        <source>reset</source>
        <translation>zurücksetzen</translation>
    </message>
    <message>
        <source>undo %1</source>
        <translation>%1 rückgängig</translation>
    </message>
    <message>
        <source>redo %1</source>
        <translation>%1 wiederholen</translation>
    </message>
    <message>
        <source>accept by rule</source>
        <translation>nach Regel annehmen</translation>
    </message>
    <message>
        <source>reject by rule</source>
        <translation>nach Regel ablehnen</translation>
    </message>
    <message>
        <source>flag by rule</source>
        <translation>nach Regel markieren</translation>
    </message>
</context>
<context>
    <name>Translations</name>
    <message>
        <source>unknown language &apos;%1&apos; (en, de, ro or system)</source>
        <translation>unbekannte Sprache „%1“ (en, de, ro oder system)</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::AboutDialog</name>
    <message>
        <source>Qt %1 (built with %2)</source>
        <translation>Qt %1 (kompiliert mit %2)</translation>
    </message>
    <message>
        <source>About tofmpi studio</source>
        <translation>Über tofmpi studio</translation>
    </message>
    <message>
        <source>Ground truth for ToF multipath planar correction</source>
        <translation>Ground Truth für die planare Mehrwegekorrektur von ToF-Kameras</translation>
    </message>
    <message>
        <source>&lt;p&gt;tofmpi turns raw Time-of-Flight recordings into vetted ground truth for multipath (MPI) planar correction, and shows what a correction network does to them.&lt;/p&gt;&lt;p&gt;It implements the method of &lt;i&gt;MPI Planar Correction of Pulse Based ToF Cameras&lt;/i&gt; (Pop and Tamas, 2022): the floor is fitted with two-stage RANSAC, its loose inliers are projected onto the tight plane and re-projected into a ground-truth depth image; a Feature Pyramid Network trained with the paper&apos;s 3D point-cloud loss corrects depth.&lt;/p&gt;&lt;p&gt;Curators review each frame here; batch jobs use the &lt;tt&gt;tofmpi&lt;/tt&gt; command (see &lt;tt&gt;man tofmpi&lt;/tt&gt;).&lt;/p&gt;</source>
        <translation>&lt;p&gt;tofmpi macht aus rohen Time-of-Flight-Aufnahmen geprüfte Ground Truth für die planare Mehrwegekorrektur (MPI) und zeigt, was ein Korrekturnetz mit ihnen macht.&lt;/p&gt;&lt;p&gt;Es implementiert die Methode aus &lt;i&gt;MPI Planar Correction of Pulse Based ToF Cameras&lt;/i&gt; (Pop und Tamas, 2022): Der Boden wird mit zweistufigem RANSAC angepasst, seine lockeren Inlier werden auf die strenge Ebene projiziert und in ein Ground-Truth-Tiefenbild zurückprojiziert; ein Feature Pyramid Network, trainiert mit der 3D-Punktwolken-Verlustfunktion der Veröffentlichung, korrigiert die Tiefe.&lt;/p&gt;&lt;p&gt;Kuratoren prüfen hier jedes Bild; Stapelverarbeitungen verwenden den Befehl &lt;tt&gt;tofmpi&lt;/tt&gt; (siehe &lt;tt&gt;man tofmpi&lt;/tt&gt;).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About</source>
        <translation>Über</translation>
    </message>
    <message>
        <source>&lt;p&gt;tofmpi studio %1 runs on:&lt;/p&gt;</source>
        <translation>&lt;p&gt;tofmpi studio %1 basiert auf:&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Libraries</source>
        <translation>Bibliotheken</translation>
    </message>
    <message>
        <source>&lt;p&gt;tofmpi is free software under the MIT licence:&lt;/p&gt;</source>
        <translation>&lt;p&gt;tofmpi ist freie Software unter der MIT-Lizenz:&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Licence</source>
        <translation>Lizenz</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::CameraDialog</name>
    <message>
        <source>Camera intrinsics</source>
        <translation>Intrinsische Kameraparameter</translation>
    </message>
    <message>
        <source>(edit values)</source>
        <translation>(Werte bearbeiten)</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <source>Focal length fx</source>
        <translation>Brennweite fx</translation>
    </message>
    <message>
        <source>Focal length fy</source>
        <translation>Brennweite fy</translation>
    </message>
    <message>
        <source>Principal point cx</source>
        <translation>Hauptpunkt cx</translation>
    </message>
    <message>
        <source>Principal point cy</source>
        <translation>Hauptpunkt cy</translation>
    </message>
    <message>
        <source>Z (along the optical axis)</source>
        <translation>Z (entlang der optischen Achse)</translation>
    </message>
    <message>
        <source>Radial (along the pixel ray)</source>
        <translation>Radial (entlang des Pixelstrahls)</translation>
    </message>
    <message>
        <source>Depth measures</source>
        <translation>Tiefe misst</translation>
    </message>
    <message>
        <source>Lens distortion</source>
        <translation>Objektivverzeichnung</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Keine</translation>
    </message>
    <message>
        <source>Brown-Conrady (k1 k2 p1 p2 k3)</source>
        <translation>Brown-Conrady (k1 k2 p1 p2 k3)</translation>
    </message>
    <message>
        <source>Rational (k1-k6, p1 p2)</source>
        <translation>Rational (k1-k6, p1 p2)</translation>
    </message>
    <message>
        <source>Undistort when back-projecting (off: coefficients are metadata, the depth is already undistorted)</source>
        <translation>Beim Rückprojizieren entzerren (aus: die Koeffizienten sind nur Metadaten, die Tiefe ist bereits entzerrt)</translation>
    </message>
    <message>
        <source>Save as the recording&apos;s sidecar (%1)</source>
        <translation>Als Begleitdatei der Aufnahme speichern (%1)</translation>
    </message>
    <message>
        <source>Current source: %1 (%2)</source>
        <translation>Aktuelle Quelle: %1 (%2)</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::CloudPanel</name>
    <message>
        <source>Raw cloud</source>
        <translation>Roh-Punktwolke</translation>
    </message>
    <message>
        <source>Ground-truth cloud</source>
        <translation>Ground-Truth-Punktwolke</translation>
    </message>
    <message>
        <source>Both: GT floor over raw</source>
        <translation>Beide: GT-Boden über Rohdaten</translation>
    </message>
    <message>
        <source>Which cloud the 3D view shows (G cycles)</source>
        <translation>Welche Punktwolke die 3D-Ansicht zeigt (G schaltet durch)</translation>
    </message>
    <message>
        <source>Colour by depth</source>
        <translation>Nach Tiefe einfärben</translation>
    </message>
    <message>
        <source>Colour by inlier class</source>
        <translation>Nach Inlier-Klasse einfärben</translation>
    </message>
    <message>
        <source>Colour by multipath estimate</source>
        <translation>Nach Mehrwegschätzung färben</translation>
    </message>
    <message>
        <source>Planes</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <source>The loose (orange) and tight (green) planes as patches</source>
        <translation>Die lockere (orange) und die strenge (grüne) Ebene als Flächenstücke</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <source>Look from the sensor again (Ctrl+R)</source>
        <translation>Wieder aus Sicht des Sensors blicken (Strg+R)</translation>
    </message>
    <message>
        <source>3D</source>
        <translation>3D</translation>
    </message>
    <message>
        <source>Corrected beside</source>
        <translation>Korrigiert daneben</translation>
    </message>
    <message>
        <source>The correction model&apos;s cloud in a second view with the same camera (B)</source>
        <translation>Die Punktwolke des Korrekturmodells in einer zweiten Ansicht mit derselben Kamera (B)</translation>
    </message>
    <message>
        <source>Corrected (model)</source>
        <translation>Korrigiert (Modell)</translation>
    </message>
    <message>
        <source>Model B</source>
        <translation>Modell B</translation>
    </message>
    <message>
        <source>Colour by correction (GT − raw)</source>
        <translation>Färbung nach Korrektur (GT − roh)</translation>
    </message>
    <message>
        <source>Inlier classes: green tight, cyan rectified floor, orange loose only. Correction: blue where the ground truth is nearer than the raw depth, red where farther</source>
        <translation>Inlier-Klassen: grün eng, cyan begradigter Boden, orange nur weit. Korrektur: blau, wo die Ground Truth näher als die Rohtiefe ist, rot, wo weiter</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::DepthPanel</name>
    <message>
        <source>Colour map of the depth images</source>
        <translation>Farbskala der Tiefenbilder</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>Ground Truth</translation>
    </message>
    <message>
        <source>Difference GT − raw</source>
        <translation>Differenz GT − roh</translation>
    </message>
    <message>
        <source>Corrected (model)</source>
        <translation>Korrigiert (Modell)</translation>
    </message>
    <message>
        <source>Corrected − raw</source>
        <translation>Korrigiert − roh</translation>
    </message>
    <message>
        <source>Corrected − GT</source>
        <translation>Korrigiert − GT</translation>
    </message>
    <message>
        <source>Multipath estimate</source>
        <translation>Mehrwegschätzung</translation>
    </message>
    <message>
        <source>Multipath estimate (physical mode, mm)</source>
        <translation>Mehrwegschätzung (physikalischer Modus, mm)</translation>
    </message>
    <message>
        <source>%1: the physical mode estimates it (Parameters: Mode)</source>
        <translation>%1: nur der physikalische Modus schätzt sie (Parameter: Modus)</translation>
    </message>
    <message>
        <source>What the second view shows</source>
        <translation>Was die zweite Ansicht zeigt</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>Nebeneinander</translation>
    </message>
    <message>
        <source>Off: one view, T toggles raw and ground truth</source>
        <translation>Aus: eine Ansicht, T wechselt zwischen Rohtiefe und Ground Truth</translation>
    </message>
    <message>
        <source>+ Corrected</source>
        <translation>+ Korrigiert</translation>
    </message>
    <message>
        <source>A third view with the model&apos;s corrected depth: raw | second view | corrected (J)</source>
        <translation>Eine dritte Ansicht mit der vom Modell korrigierten Tiefe: roh | zweite Ansicht | korrigiert (J)</translation>
    </message>
    <message>
        <source>2D</source>
        <translation>2D</translation>
    </message>
    <message>
        <source>Loose</source>
        <translation>Locker</translation>
    </message>
    <message>
        <source>Tight</source>
        <translation>Streng</translation>
    </message>
    <message>
        <source>Changed</source>
        <translation>Geändert</translation>
    </message>
    <message>
        <source>Loose inliers of stage 1 (1)</source>
        <translation>Lockere Inlier der Stufe 1 (1)</translation>
    </message>
    <message>
        <source>Tight inliers of stage 2 (2)</source>
        <translation>Strenge Inlier der Stufe 2 (2)</translation>
    </message>
    <message>
        <source>Pixels the ground truth changed (3)</source>
        <translation>Von der Ground Truth geänderte Pixel (3)</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>Roh</translation>
    </message>
    <message>
        <source>Corrected: no model result (Model &gt; Load model)</source>
        <translation>Korrigiert: kein Modellergebnis (Modell &gt; Modell laden)</translation>
    </message>
    <message>
        <source>Difference GT − raw (changed pixels)</source>
        <translation>Differenz GT − roh (geänderte Pixel)</translation>
    </message>
    <message>
        <source>%1: no model result (Model &gt; Load model)</source>
        <translation>%1: kein Modellergebnis (Modell &gt; Modell laden)</translation>
    </message>
    <message>
        <source>A: %1</source>
        <translation>A: %1</translation>
    </message>
    <message>
        <source>B: %1</source>
        <translation>B: %1</translation>
    </message>
    <message>
        <source>%1 (running...)</source>
        <translation>%1 (läuft...)</translation>
    </message>
    <message>
        <source>A − B</source>
        <translation>A − B</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::DepthView</name>
    <message>
        <source>%1, %2: no depth</source>
        <translation>%1, %2: keine Tiefe</translation>
    </message>
    <message>
        <source>%1, %2: no value</source>
        <translation>%1, %2: kein Wert</translation>
    </message>
    <message>
        <source>No image</source>
        <translation>Kein Bild</translation>
    </message>
    <message>
        <source>%1: no image</source>
        <translation>%1: kein Bild</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::Filmstrip</name>
    <message>
        <source>The frames around the one shown (a bar in each status&apos;s colour); click to go to one, the wheel scrolls</source>
        <translation>Die Bilder um das gezeigte (ein Balken in der Farbe ihres Status); Klick springt hin, das Mausrad blättert</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::FrameBrowser</name>
    <message>
        <source>All frames</source>
        <translation>Alle Bilder</translation>
    </message>
    <message>
        <source>Next pending</source>
        <translation>Nächstes offenes</translation>
    </message>
    <message>
        <source>Jump to the next pending frame (Shift+Right)</source>
        <translation>Zum nächsten offenen Bild springen (Umschalt+Rechts)</translation>
    </message>
    <message>
        <source>No review project</source>
        <translation>Kein Prüfprojekt</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; frames: &lt;span style=&apos;color:%6&apos;&gt;%2 pending&lt;/span&gt;, &lt;span style=&apos;color:%7&apos;&gt;%3 accepted&lt;/span&gt;, &lt;span style=&apos;color:%8&apos;&gt;%4 rejected&lt;/span&gt;, &lt;span style=&apos;color:%9&apos;&gt;%5 flagged&lt;/span&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; Bilder: &lt;span style=&apos;color:%6&apos;&gt;%2 offen&lt;/span&gt;, &lt;span style=&apos;color:%7&apos;&gt;%3 angenommen&lt;/span&gt;, &lt;span style=&apos;color:%8&apos;&gt;%4 abgelehnt&lt;/span&gt;, &lt;span style=&apos;color:%9&apos;&gt;%5 markiert&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Conflicts</source>
        <translation>Konflikte</translation>
    </message>
    <message>
        <source>Show the frames of a status, or the conflicts of a merged project</source>
        <translation>Die Bilder eines Status zeigen, oder die Konflikte eines zusammengeführten Projekts</translation>
    </message>
    <message>
        <source>Rule, e.g. floor_rms_after_mm &lt; 2 &amp;&amp; warnings == 0</source>
        <translation>Regel, z. B. floor_rms_after_mm &lt; 2 &amp;&amp; warnings == 0</translation>
    </message>
    <message>
        <source>Apply to pending</source>
        <translation>Auf offene anwenden</translation>
    </message>
    <message>
        <source>Accept, reject or flag the pending frames that match the rule, as one undoable step</source>
        <translation>Die offenen Bilder, die die Regel erfüllen, annehmen, ablehnen oder markieren, als ein rückgängig machbarer Schritt</translation>
    </message>
    <message>
        <source>Accept matching pending frames…</source>
        <translation>Passende offene Bilder annehmen…</translation>
    </message>
    <message>
        <source>Reject matching pending frames…</source>
        <translation>Passende offene Bilder ablehnen…</translation>
    </message>
    <message>
        <source>Flag matching pending frames…</source>
        <translation>Passende offene Bilder markieren…</translation>
    </message>
    <message>
        <source>quality %v / %m</source>
        <translation>Qualität %v / %m</translation>
    </message>
    <message>
        <source>Scan quality</source>
        <translation>Qualität berechnen</translation>
    </message>
    <message>
        <source>Compute the ground-truth quality of every frame that has none, or one made with other parameters (in the background, kept in the review project)</source>
        <translation>Die Ground-Truth-Qualität jedes Bildes berechnen, das keine hat oder eine mit anderen Parametern (im Hintergrund, im Review-Projekt gespeichert)</translation>
    </message>
    <message>
        <source>Conflicts (%1)</source>
        <translation>Konflikte (%1)</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) match</source>
        <translation>
            <numerusform>%n Bild passt</numerusform>
            <numerusform>%n Bilder passen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n of them pending</source>
        <translation>
            <numerusform>%n davon offen</numerusform>
            <numerusform>%n davon offen</numerusform>
        </translation>
    </message>
    <message>
        <source>(%1 of %2 frames have a quality yet)</source>
        <translation>(%1 von %2 Bildern haben schon eine Qualität)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Frame %1 was a conflict of the merge:&lt;/b&gt; %2</source>
        <translation>&lt;b&gt;Bild %1 war ein Konflikt der Zusammenführung:&lt;/b&gt; %2</translation>
    </message>
    <message>
        <source>Decided since: %1</source>
        <translation>Seitdem entschieden: %1</translation>
    </message>
    <message>
        <source>Cancel scan</source>
        <translation>Berechnung abbrechen</translation>
    </message>
    <message>
        <source>model %v / %m</source>
        <translation>Modell %v / %m</translation>
    </message>
    <message>
        <source>The loaded model&apos;s error against the ground truth of every frame, measured in the background while the studio is idle and kept in the review project</source>
        <translation>Der Fehler des geladenen Modells gegenüber der Ground Truth jedes Bildes, im Hintergrund gemessen, während das Studio untätig ist, und im Review-Projekt gespeichert</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop measuring the model (what was measured is kept)</source>
        <translation>Die Messung des Modells beenden (das Gemessene bleibt erhalten)</translation>
    </message>
    <message>
        <source>Show only the frames whose quality matches a rule, in the --accept-if grammar of batch-gt: NAME OP NUMBER joined by &amp;&amp;; names: %1 (model_*: the loaded model&apos;s error). A frame with a warning matches only a rule with a clause on warnings.</source>
        <translation>Nur die Bilder zeigen, deren Qualität eine Regel erfüllt, in der --accept-if-Grammatik von batch-gt: NAME OP ZAHL, verbunden mit &amp;&amp;; Namen: %1 (model_*: der Fehler des geladenen Modells). Ein Bild mit einer Warnung erfüllt nur eine Regel mit einer Bedingung auf warnings.</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::FrameTableModel</name>
    <message>
        <source>%1 by %2 at %3</source>
        <translation>%1 von %2 am %3</translation>
    </message>
    <message>
        <source>own</source>
        <translation>eigene</translation>
    </message>
    <message>
        <source>This frame has its own parameters</source>
        <translation>Dieses Bild hat eigene Parameter</translation>
    </message>
    <message>
        <source>Project defaults</source>
        <translation>Projektstandards</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Params</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Notiz</translation>
    </message>
    <message>
        <source>Made with other parameters than the frame&apos;s; the quality scan makes it again.</source>
        <translation>Mit anderen Parametern als denen des Bildes berechnet; die Qualitätsberechnung wiederholt es.</translation>
    </message>
    <message>
        <source>Tight inliers, % of the valid points (inlier_fraction)</source>
        <translation>Enge Inlier, % der gültigen Punkte (inlier_fraction)</translation>
    </message>
    <message>
        <source>Floor RMS of the raw depth against the ground-truth plane, mm</source>
        <translation>Boden-RMS der Rohtiefe gegen die Ground-Truth-Ebene, mm</translation>
    </message>
    <message>
        <source>Floor RMS of the ground truth, mm</source>
        <translation>Boden-RMS der Ground Truth, mm</translation>
    </message>
    <message>
        <source>Floor pixels that got a ground truth, %</source>
        <translation>Bodenpixel mit Ground Truth, %</translation>
    </message>
    <message>
        <source>Angle between the loose and the tight plane&apos;s normal, degrees</source>
        <translation>Winkel zwischen der Normalen der weiten und der engen Ebene, Grad</translation>
    </message>
    <message>
        <source>The floor axis&apos;s pitch, degrees</source>
        <translation>Neigung der Bodenachse, Grad</translation>
    </message>
    <message>
        <source>The floor axis&apos;s roll, degrees</source>
        <translation>Rollwinkel der Bodenachse, Grad</translation>
    </message>
    <message>
        <source>Physical mode: the estimated multipath on the floor (median), mm</source>
        <translation>Physikalischer Modus: die geschätzte Mehrwegeausbreitung auf dem Boden (Median), mm</translation>
    </message>
    <message>
        <source>Warnings of the ground truth (what the engine cannot stand behind)</source>
        <translation>Warnungen der Ground Truth (wofür die Engine nicht einstehen kann)</translation>
    </message>
    <message>
        <source>Inliers %</source>
        <translation>Inlier %</translation>
    </message>
    <message>
        <source>Raw mm</source>
        <translation>Roh mm</translation>
    </message>
    <message>
        <source>GT mm</source>
        <translation>GT mm</translation>
    </message>
    <message>
        <source>Fill %</source>
        <translation>Füllung %</translation>
    </message>
    <message>
        <source>Normals °</source>
        <translation>Normalen °</translation>
    </message>
    <message>
        <source>Pitch °</source>
        <translation>Neigung °</translation>
    </message>
    <message>
        <source>Roll °</source>
        <translation>Rollen °</translation>
    </message>
    <message>
        <source>MPI mm</source>
        <translation>MPI mm</translation>
    </message>
    <message>
        <source>Warn.</source>
        <translation>Warn.</translation>
    </message>
    <message numerus="yes">
        <source>%1: the floor %2 mm RMS from the ground truth (raw %3 mm) over %n pixel(s); all pixels %4 mm; inference %5 ms</source>
        <translation>
            <numerusform>%1: der Boden %2 mm RMS von der Ground Truth entfernt (roh %3 mm) über %n Pixel; alle Pixel %4 mm; Inferenz %5 ms</numerusform>
            <numerusform>%1: der Boden %2 mm RMS von der Ground Truth entfernt (roh %3 mm) über %n Pixel; alle Pixel %4 mm; Inferenz %5 ms</numerusform>
        </translation>
    </message>
    <message>
        <source>Measured against a ground truth of other parameters than the frame&apos;s; the model scan measures it again.</source>
        <translation>Gegen eine Ground Truth mit anderen Parametern als denen des Bildes gemessen; die Modellmessung misst es erneut.</translation>
    </message>
    <message>
        <source>Model %1: RMS of its correction against the ground truth on the floor, mm (red: farther from it than the raw depth)</source>
        <translation>Modell %1: RMS seiner Korrektur gegenüber der Ground Truth auf dem Boden, mm (rot: weiter von ihr entfernt als die Rohtiefe)</translation>
    </message>
    <message>
        <source>Model mm</source>
        <translation>Modell mm</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::HintsDialog</name>
    <message>
        <source>Getting started — tofmpi studio</source>
        <translation>Erste Schritte — tofmpi studio</translation>
    </message>
    <message>
        <source>Show these hints at start</source>
        <translation>Diese Hinweise beim Start anzeigen</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Reviewing a recording&lt;/h3&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Open&lt;/b&gt; a recording with Ctrl+O, or drop it on the window. Its review project (&lt;tt&gt;.tofmpi.json&lt;/tt&gt;) is created beside it, or in &lt;tt&gt;~/.local/share/tofmpi/reviews/&lt;/tt&gt; when its folder is read-only, and every decision is saved at once.&lt;/li&gt;&lt;li&gt;The &lt;b&gt;2D panel&lt;/b&gt; shows the raw depth beside the ground truth; the &lt;b&gt;3D panel&lt;/b&gt; the point cloud with the fitted floor planes. Hover a pixel to see it in 3D; click a point in 3D to see it in 2D.&lt;/li&gt;&lt;li&gt;Tune the &lt;b&gt;loose and tight thresholds and angles&lt;/b&gt; in the ground-truth panel on the right; the fit updates live. Set the camera pitch first when the floor is not found.&lt;/li&gt;&lt;li&gt;Press &lt;b&gt;A&lt;/b&gt; to accept, &lt;b&gt;R&lt;/b&gt; to reject or &lt;b&gt;F&lt;/b&gt; to flag the frame; the studio steps to the next one. Ctrl+Z undoes.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Shift+Right&lt;/b&gt; jumps to the next pending frame; the frame list on the left shows each frame&apos;s status.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;F1 lists every shortcut. Model &amp;gt; Load model runs a correction model on the frames.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Eine Aufnahme prüfen&lt;/h3&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Öffnen&lt;/b&gt; Sie eine Aufnahme mit Strg+O oder ziehen Sie sie auf das Fenster. Ihr Prüfprojekt (&lt;tt&gt;.tofmpi.json&lt;/tt&gt;) wird daneben angelegt (oder in &lt;tt&gt;~/.local/share/tofmpi/reviews/&lt;/tt&gt;, wenn ihr Ordner schreibgeschützt ist), und jede Entscheidung wird sofort gespeichert.&lt;/li&gt;&lt;li&gt;Das &lt;b&gt;2D-Panel&lt;/b&gt; zeigt die Rohtiefe neben der Ground Truth, das &lt;b&gt;3D-Panel&lt;/b&gt; die Punktwolke mit den angepassten Bodenebenen. Zeigen Sie mit der Maus auf ein Pixel, um es in 3D zu sehen; klicken Sie in 3D auf einen Punkt, um ihn in 2D zu sehen.&lt;/li&gt;&lt;li&gt;Stellen Sie die &lt;b&gt;lockeren und strengen Schwellen und Winkel&lt;/b&gt; im Ground-Truth-Panel rechts ein; die Anpassung wird sofort aktualisiert. Stellen Sie zuerst die Kameraneigung ein, wenn der Boden nicht gefunden wird.&lt;/li&gt;&lt;li&gt;Drücken Sie &lt;b&gt;A&lt;/b&gt;, um das Bild anzunehmen, &lt;b&gt;R&lt;/b&gt;, um es abzulehnen, oder &lt;b&gt;F&lt;/b&gt;, um es zu markieren; das Studio wechselt dann zum nächsten Bild. Strg+Z macht die Entscheidung rückgängig.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Umschalt+Rechts&lt;/b&gt; springt zum nächsten offenen Bild; die Bildliste links zeigt den Status jedes Bildes.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;F1 listet alle Tastenkürzel auf. Modell &amp;gt; Modell laden wendet ein Korrekturmodell auf die Bilder an.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::HistogramDialog</name>
    <message>
        <source>Curvature-gradient histograms</source>
        <translation>Krümmungsgradienten-Histogramme</translation>
    </message>
    <message>
        <source>Each frame is measured on its ground truth&apos;s floor pixels, the same pixels for raw, ground truth and corrected, in their least-squares plane.</source>
        <translation>Jedes Bild wird auf den Bodenpixeln seiner Ground Truth gemessen, denselben Pixeln für Rohdaten, Ground Truth und Korrektur, in deren Ausgleichsebene.</translation>
    </message>
    <message>
        <source>Accepted frames</source>
        <translation>Angenommene Bilder</translation>
    </message>
    <message>
        <source>All frames</source>
        <translation>Alle Bilder</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Bereich</translation>
    </message>
    <message>
        <source>Compute</source>
        <translation>Berechnen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Save PNG...</source>
        <translation>PNG speichern...</translation>
    </message>
    <message>
        <source>Save SVG...</source>
        <translation>SVG speichern...</translation>
    </message>
    <message>
        <source>Save CSV...</source>
        <translation>CSV speichern...</translation>
    </message>
    <message>
        <source>PNG (*.png)</source>
        <translation>PNG (*.png)</translation>
    </message>
    <message>
        <source>SVG (*.svg)</source>
        <translation>SVG (*.svg)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Save the histograms</source>
        <translation>Histogramme speichern</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>%1: mean %2, std %3 (%4 frames)</source>
        <translation>%1: Mittelwert %2, Std.-Abw. %3 (%4 Bilder)</translation>
    </message>
    <message>
        <source>curvature gradient (bin centres)</source>
        <translation>Krümmungsgradient (Klassenmitten)</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Press Compute</source>
        <translation>Klicken Sie auf „Berechnen“</translation>
    </message>
    <message>
        <source>Curvature gradient, %1 frames</source>
        <translation>Krümmungsgradient, %1 Bilder</translation>
    </message>
    <message>
        <source>%1 frames left out (no plane or no ground truth)</source>
        <translation>%1 Bilder ausgelassen (keine Ebene oder keine Ground Truth)</translation>
    </message>
    <message>
        <source>corrected by %1</source>
        <translation>korrigiert durch %1</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::MainWindow</name>
    <message>
        <source>Depth topic</source>
        <translation>Tiefen-Topic</translation>
    </message>
    <message>
        <source>%1 holds several depth topics. Which one is reviewed? (The choice is kept in the review project.)</source>
        <translation>%1 enthält mehrere Tiefen-Topics. Welches wird geprüft? (Die Wahl wird im Prüfprojekt gespeichert.)</translation>
    </message>
    <message>
        <source>%1 — %2, %3x%4, frames: %5</source>
        <translation>%1 — %2, %3x%4, Bilder: %5</translation>
    </message>
    <message>
        <source>; kept in the review project</source>
        <translation>; im Review-Projekt gespeichert</translation>
    </message>
    <message>
        <source>Estimating the recording&apos;s floor axis from up to 24 of its frames…</source>
        <translation>Die Bodenachse der Aufnahme wird aus bis zu 24 ihrer Bilder geschätzt…</translation>
    </message>
    <message>
        <source>The recording&apos;s floor axis was not estimated: %1</source>
        <translation>Die Bodenachse der Aufnahme wurde nicht geschätzt: %1</translation>
    </message>
    <message>
        <source>The recording&apos;s floor axis was not saved: %1</source>
        <translation>Die Bodenachse der Aufnahme wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>The recording&apos;s floor axis: pitch %1°, roll %2° from %3 of %4 sampled frames, %5 disagreeing by more than %6°%7</source>
        <translation>Bodenachse der Aufnahme: Neigung %1°, Rollwinkel %2° aus %3 von %4 Stichprobenbildern, %5 weichen um mehr als %6° ab%7</translation>
    </message>
    <message>
        <source>tofmpi studio</source>
        <translation>tofmpi studio</translation>
    </message>
    <message>
        <source>Hide this notice</source>
        <translation>Diesen Hinweis ausblenden</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>Ground Truth</translation>
    </message>
    <message>
        <source>3D pick %1</source>
        <translation>3D-Auswahl %1</translation>
    </message>
    <message>
        <source>3D %1 ms</source>
        <translation>3D %1 ms</translation>
    </message>
    <message>
        <source>Set the parameters of frame %1</source>
        <translation>Parameter von Bild %1 festlegen</translation>
    </message>
    <message>
        <source>Model run cancelled</source>
        <translation>Modelllauf abgebrochen</translation>
    </message>
    <message>
        <source>3D pick (corrected) %1</source>
        <translation>3D-Auswahl (korrigiert) %1</translation>
    </message>
    <message>
        <source>Previous frame (Left)</source>
        <translation>Vorheriges Bild (Links)</translation>
    </message>
    <message>
        <source>Next frame (Right)</source>
        <translation>Nächstes Bild (Rechts)</translation>
    </message>
    <message>
        <source>Frame index (0-based)</source>
        <translation>Bildindex (ab 0)</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>%1: the recording has no frames</source>
        <translation>%1: Die Aufnahme enthält keine Bilder</translation>
    </message>
    <message>
        <source>%1: unexpected error: %2</source>
        <translation>%1: unerwarteter Fehler: %2</translation>
    </message>
    <message>
        <source>Cannot open recording</source>
        <translation>Aufnahme kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>%1 — tofmpi studio</source>
        <translation>%1 — tofmpi studio</translation>
    </message>
    <message>
        <source>Review project: %1</source>
        <translation>Prüfprojekt: %1</translation>
    </message>
    <message>
        <source>%1
The review project was not opened and is left untouched; decisions are disabled. Move or repair the file, or open the recording with --project FILE.</source>
        <translation>%1
Das Prüfprojekt wurde nicht geöffnet und bleibt unverändert; Entscheidungen sind deaktiviert. Verschieben oder reparieren Sie die Datei, oder öffnen Sie die Aufnahme mit --project DATEI.</translation>
    </message>
    <message>
        <source>Cannot save the camera</source>
        <translation>Kameraparameter können nicht gespeichert werden</translation>
    </message>
    <message>
        <source>No pending frame left</source>
        <translation>Kein offenes Bild mehr</translation>
    </message>
    <message>
        <source>of %1</source>
        <translation>von %1</translation>
    </message>
    <message>
        <source>no review</source>
        <translation>keine Prüfung</translation>
    </message>
    <message>
        <source>No recording (File &gt; Open recording...)</source>
        <translation>Keine Aufnahme (Datei &gt; Aufnahme öffnen...)</translation>
    </message>
    <message>
        <source>%1 [%2, %3×%4]</source>
        <translation>%1 [%2, %3×%4]</translation>
    </message>
    <message>
        <source>
review: %1</source>
        <translation>
Prüfprojekt: %1</translation>
    </message>
    <message>
        <source>frame %1 of %2</source>
        <translation>Bild %1 von %2</translation>
    </message>
    <message>
        <source>intrinsics: %1, fx %2 fy %3 cx %4 cy %5, %6 depth</source>
        <translation>intrinsische Parameter: %1, fx %2 fy %3 cx %4 cy %5, Tiefe: %6</translation>
    </message>
    <message>
        <source> (+%1 more)</source>
        <translation> (+%1 weitere)</translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>Aufnahme öffnen</translation>
    </message>
    <message>
        <source>Recordings (%1);;All files (*)</source>
        <translation>Aufnahmen (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Recording info — %1</source>
        <translation>Aufnahmeinformationen — %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open recording...</source>
        <translation>&amp;Aufnahme öffnen...</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Recording &amp;info</source>
        <translation>Aufnahme&amp;informationen</translation>
    </message>
    <message>
        <source>&amp;Camera intrinsics...</source>
        <translation>Intrinsische &amp;Kameraparameter...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Review</source>
        <translation>&amp;Prüfung</translation>
    </message>
    <message>
        <source>&amp;Accept frame</source>
        <translation>Bild &amp;annehmen</translation>
    </message>
    <message>
        <source>&amp;Reject frame</source>
        <translation>Bild ab&amp;lehnen</translation>
    </message>
    <message>
        <source>&amp;Flag frame...</source>
        <translation>Bild &amp;markieren...</translation>
    </message>
    <message>
        <source>Edit &amp;note...</source>
        <translation>&amp;Notiz bearbeiten...</translation>
    </message>
    <message>
        <source>&amp;Copy parameters from previous frame</source>
        <translation>Parameter vom vorherigen Bild &amp;kopieren</translation>
    </message>
    <message>
        <source>Apply parameters to &amp;following pending frames</source>
        <translation>Parameter auf &amp;folgende offene Bilder anwenden</translation>
    </message>
    <message>
        <source>Use the &amp;default parameters</source>
        <translation>&amp;Standardparameter verwenden</translation>
    </message>
    <message>
        <source>&amp;Make these parameters the project&apos;s defaults</source>
        <translation>Diese Parameter als Projektstandar&amp;d festlegen</translation>
    </message>
    <message>
        <source>Ad&amp;vance after decision</source>
        <translation>Nach der Entscheidung &amp;weiter</translation>
    </message>
    <message>
        <source>F&amp;rame</source>
        <translation>B&amp;ild</translation>
    </message>
    <message>
        <source>&amp;Previous</source>
        <translation>&amp;Vorheriges</translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation>&amp;Nächstes</translation>
    </message>
    <message>
        <source>Next p&amp;ending</source>
        <translation>Nächstes &amp;offenes</translation>
    </message>
    <message>
        <source>&amp;First</source>
        <translation>&amp;Erstes</translation>
    </message>
    <message>
        <source>&amp;Last</source>
        <translation>&amp;Letztes</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Toggle raw / ground truth (single view)</source>
        <translation>Roh / Ground Truth &amp;umschalten (Einzelansicht)</translation>
    </message>
    <message>
        <source>Side by &amp;side</source>
        <translation>&amp;Nebeneinander</translation>
    </message>
    <message>
        <source>&amp;Difference image</source>
        <translation>&amp;Differenzbild</translation>
    </message>
    <message>
        <source>Overlay &amp;loose inliers</source>
        <translation>&amp;Lockere Inlier einblenden</translation>
    </message>
    <message>
        <source>Overlay t&amp;ight inliers</source>
        <translation>&amp;Strenge Inlier einblenden</translation>
    </message>
    <message>
        <source>Overlay &amp;changed pixels</source>
        <translation>&amp;Geänderte Pixel einblenden</translation>
    </message>
    <message>
        <source>3D: cycle raw / &amp;ground truth / both</source>
        <translation>3D: Roh / Ground &amp;Truth / beide durchschalten</translation>
    </message>
    <message>
        <source>3D: colour by inlier c&amp;lass</source>
        <translation>3D: nach Inlier-&amp;Klasse einfärben</translation>
    </message>
    <message>
        <source>&amp;Reset 3D view</source>
        <translation>3D-Ansicht zu&amp;rücksetzen</translation>
    </message>
    <message>
        <source>Reset 2D &amp;zoom</source>
        <translation>2D-&amp;Zoom zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Model</source>
        <translation>&amp;Modell</translation>
    </message>
    <message>
        <source>&amp;Load model...</source>
        <translation>Modell &amp;laden...</translation>
    </message>
    <message>
        <source>&amp;Run on this frame</source>
        <translation>&amp;Auf diesem Bild ausführen</translation>
    </message>
    <message>
        <source>Run on every frame &amp;shown</source>
        <translation>Bei jedem angezeigten Bild aus&amp;führen</translation>
    </message>
    <message>
        <source>Curvature-gradient &amp;histograms...</source>
        <translation>Krümmungsgradienten-&amp;Histogramme...</translation>
    </message>
    <message>
        <source>&amp;Cancel the run</source>
        <translation>Lauf a&amp;bbrechen</translation>
    </message>
    <message>
        <source>2D: corrected depth as a &amp;third view</source>
        <translation>2D: korrigierte Tiefe als &amp;dritte Ansicht</translation>
    </message>
    <message>
        <source>3D: corrected cloud &amp;beside (linked cameras)</source>
        <translation>3D: korrigierte Punktwolke da&amp;neben (gekoppelte Kameras)</translation>
    </message>
    <message>
        <source>Show the &amp;corrected depth</source>
        <translation>&amp;Korrigierte Tiefe anzeigen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;Getting started</source>
        <translation>&amp;Erste Schritte</translation>
    </message>
    <message>
        <source>&amp;About tofmpi studio</source>
        <translation>Ü&amp;ber tofmpi studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Keyboard&lt;/h3&gt;&lt;table cellspacing=&apos;4&apos;&gt;</source>
        <translation>&lt;h3&gt;Tastatur&lt;/h3&gt;&lt;table cellspacing=&apos;4&apos;&gt;</translation>
    </message>
    <message>
        <source>&lt;/table&gt;&lt;h3&gt;Mouse&lt;/h3&gt;&lt;table cellspacing=&apos;4&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D wheel&lt;/b&gt;&lt;/td&gt;&lt;td&gt;zoom around the cursor (both views)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;pan when zoomed; double click resets&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D hover&lt;/b&gt;&lt;/td&gt;&lt;td&gt;value readout; the pixel is marked in 3D&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;3D left drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;rotate; Shift or middle drag pans; wheel zooms&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;3D click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;pick a point; it is marked in 2D&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;/table&gt;&lt;h3&gt;Maus&lt;/h3&gt;&lt;table cellspacing=&apos;4&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D: Mausrad&lt;/b&gt;&lt;/td&gt;&lt;td&gt;um den Mauszeiger zoomen (beide Ansichten)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D: Ziehen&lt;/b&gt;&lt;/td&gt;&lt;td&gt;verschieben, wenn gezoomt; Doppelklick setzt zurück&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D: Zeigen&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Wertanzeige; das Pixel wird in 3D markiert&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;3D: Ziehen mit linker Taste&lt;/b&gt;&lt;/td&gt;&lt;td&gt;drehen; Umschalt oder Ziehen mit mittlerer Taste verschiebt; Mausrad zoomt&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;3D: Klick&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Punkt auswählen; er wird in 2D markiert&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <source>Keyboard shortcuts — tofmpi studio</source>
        <translation>Tastenkürzel — tofmpi studio</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>Clear the list</source>
        <translation>Liste leeren</translation>
    </message>
    <message>
        <source>Frame %1: no 3D view: %2</source>
        <translation>Bild %1: keine 3D-Ansicht: %2</translation>
    </message>
    <message>
        <source>Frame %1: no ground-truth cloud: %2</source>
        <translation>Bild %1: keine Ground-Truth-Punktwolke: %2</translation>
    </message>
    <message>
        <source>Frame %1: %2</source>
        <translation>Bild %1: %2</translation>
    </message>
    <message>
        <source>Model not loaded: %1</source>
        <translation>Modell nicht geladen: %1</translation>
    </message>
    <message>
        <source>Model %1 loaded (%2)</source>
        <translation>Modell %1 geladen (%2)</translation>
    </message>
    <message>
        <source>Load correction model</source>
        <translation>Korrekturmodell laden</translation>
    </message>
    <message>
        <source>Models (*.model *.tofmpi *.pt *.pth *.ckpt);;All files (*)</source>
        <translation>Modelle (*.model *.tofmpi *.pt *.pth *.ckpt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Running the model on frame %1...</source>
        <translation>Modell wird auf Bild %1 ausgeführt...</translation>
    </message>
    <message>
        <source>Model: %1</source>
        <translation>Modell: %1</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Frame %1 corrected by %2 in %3</source>
        <translation>Bild %1 von %2 in %3 korrigiert</translation>
    </message>
    <message>
        <source>Flag frame %1</source>
        <translation>Bild %1 markieren</translation>
    </message>
    <message>
        <source>Note (optional):</source>
        <translation>Notiz (optional):</translation>
    </message>
    <message>
        <source>Note of frame %1</source>
        <translation>Notiz zu Bild %1</translation>
    </message>
    <message>
        <source>Note:</source>
        <translation>Notiz:</translation>
    </message>
    <message>
        <source>Frame %1 is not in the review project (%2 frames)</source>
        <translation>Bild %1 ist nicht im Prüfprojekt (%2 Bilder)</translation>
    </message>
    <message>
        <source>The decision was not saved: %1</source>
        <translation>Die Entscheidung wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Frame %1: %2 (saved)</source>
        <translation>Bild %1: %2 (gespeichert)</translation>
    </message>
    <message>
        <source>Parameters not applied: %1</source>
        <translation>Parameter nicht übernommen: %1</translation>
    </message>
    <message>
        <source>The parameters were not saved: %1</source>
        <translation>Die Parameter wurden nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Copy the parameters of frame %1 to frame %2</source>
        <translation>Parameter von Bild %1 auf Bild %2 kopieren</translation>
    </message>
    <message>
        <source>Apply the parameters of frame %1 to %2 following frames</source>
        <translation>Parameter von Bild %1 auf %2 folgende Bilder anwenden</translation>
    </message>
    <message>
        <source>Parameters applied to %1 following pending frames; %2 decided frames kept</source>
        <translation>Parameter auf %1 folgende offene Bilder angewendet; %2 bereits entschiedene Bilder beibehalten</translation>
    </message>
    <message>
        <source>Use the default parameters for frame %1</source>
        <translation>Standardparameter für Bild %1 verwenden</translation>
    </message>
    <message>
        <source>Change the project&apos;s defaults</source>
        <translation>Projektstandards ändern</translation>
    </message>
    <message>
        <source>The defaults were not saved: %1</source>
        <translation>Die Standardwerte wurden nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Project defaults changed (saved)</source>
        <translation>Projektstandards geändert (gespeichert)</translation>
    </message>
    <message>
        <source>The review position was not saved: %1</source>
        <translation>Die Prüfposition wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>A model is training (Model &gt; Train on accepted frames...). Quit anyway? The run is cancelled; its weights so far stay in its checkpoint.</source>
        <translation>Ein Modell wird trainiert (Modell &gt; Mit angenommenen Bildern trainieren...). Trotzdem beenden? Der Lauf wird abgebrochen; seine bisherigen Gewichte bleiben in seinem Checkpoint.</translation>
    </message>
    <message>
        <source>&amp;Train on accepted frames...</source>
        <translation>Mit angenommenen Bildern &amp;trainieren...</translation>
    </message>
    <message>
        <source>&amp;Fast inference (bf16)</source>
        <translation>&amp;Schnelle Inferenz (bf16)</translation>
    </message>
    <message>
        <source>Runs the network in bfloat16: about twice as fast, the correction within about 0.1 mm of float&apos;s (residual-head models)</source>
        <translation>Rechnet das Netz in bfloat16: etwa doppelt so schnell, die Korrektur auf etwa 0,1 mm wie in float (Modelle mit Residual-Kopf)</translation>
    </message>
    <message>
        <source>This CPU has no native bfloat16 (avx512_bf16): the models run in float</source>
        <translation>Diese CPU rechnet bfloat16 nicht nativ (avx512_bf16): die Modelle rechnen in float</translation>
    </message>
    <message>
        <source>Models run in bfloat16</source>
        <translation>Modelle rechnen in bfloat16</translation>
    </message>
    <message>
        <source>Models run in float</source>
        <translation>Modelle rechnen in float</translation>
    </message>
    <message>
        <source>3D pick (model B) %1</source>
        <translation>3D-Auswahl (Modell B) %1</translation>
    </message>
    <message>
        <source>C&amp;ompare with another model...</source>
        <translation>Mit anderem Modell &amp;vergleichen...</translation>
    </message>
    <message>
        <source>Comparing %1 (A) with %2 (B)</source>
        <translation>Vergleich von %1 (A) mit %2 (B)</translation>
    </message>
    <message>
        <source>Load a second model to compare with (Model &gt; Load model): the active one is A, the other B</source>
        <translation>Laden Sie ein zweites Modell zum Vergleich (Modell &gt; Modell laden): das aktive ist A, das andere B</translation>
    </message>
    <message>
        <source>Compare with</source>
        <translation>Vergleichen mit</translation>
    </message>
    <message>
        <source>Model B (A is the active model, %1):</source>
        <translation>Modell B (A ist das aktive Modell, %1):</translation>
    </message>
    <message>
        <source>A: %1</source>
        <translation>A: %1</translation>
    </message>
    <message>
        <source>B: %1</source>
        <translation>B: %1</translation>
    </message>
    <message>
        <source>Quality of %1 frames made in %2 s (%3 without a ground truth)</source>
        <translation>Qualität von %1 Bildern in %2 s berechnet (%3 ohne Ground Truth)</translation>
    </message>
    <message>
        <source>The decisions were not saved: %1</source>
        <translation>Die Entscheidungen wurden nicht gespeichert: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s): %1 (saved)</source>
        <translation>
            <numerusform>%n Bild: %1 (gespeichert)</numerusform>
            <numerusform>%n Bilder: %1 (gespeichert)</numerusform>
        </translation>
    </message>
    <message>
        <source>Rule not applied: %1</source>
        <translation>Regel nicht angewendet: %1</translation>
    </message>
    <message>
        <source>No pending frame matches %1.</source>
        <translation>Kein offenes Bild erfüllt %1.</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Annehmen</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>Ablehnen</translation>
    </message>
    <message>
        <source>Flag</source>
        <translation>Markieren</translation>
    </message>
    <message>
        <source>Apply to pending frames</source>
        <translation>Auf offene Bilder anwenden</translation>
    </message>
    <message numerus="yes">
        <source>%1 %n pending frame(s) matching
%2
?</source>
        <translation>
            <numerusform>%1: %n offenes Bild, das
%2
erfüllt?</numerusform>
            <numerusform>%1: %n offene Bilder, die
%2
erfüllen?</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 %n pending frame(s) by rule</source>
        <translation>
            <numerusform>%1: %n offenes Bild nach Regel</numerusform>
            <numerusform>%1: %n offene Bilder nach Regel</numerusform>
        </translation>
    </message>
    <message>
        <source>Recording overview</source>
        <translation>Aufnahmeübersicht</translation>
    </message>
    <message>
        <source>&amp;Fit the 2D and 3D views to the image</source>
        <translation>2D- und 3D-Ansichten an das Bild &amp;anpassen</translation>
    </message>
    <message>
        <source>Share the width between the 2D images and the 3D view by the image&apos;s aspect; moving the divider by hand turns it off</source>
        <translation>Die Breite nach dem Seitenverhältnis des Bildes zwischen den 2D-Bildern und der 3D-Ansicht teilen; ein Verschieben des Trenners von Hand schaltet es aus</translation>
    </message>
    <message>
        <source>Model measured on %1 frames in %2 s (%3 without a result)</source>
        <translation>Modell auf %1 Bildern in %2 s gemessen (%3 ohne Ergebnis)</translation>
    </message>
    <message>
        <source>The model was not measured: %1</source>
        <translation>Das Modell wurde nicht gemessen: %1</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::ModelBar</name>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source> Model </source>
        <translation> Modell </translation>
    </message>
    <message>
        <source>The active correction model (the 2D corrected views, the corrected cloud and the histograms use it); results are kept per frame and model</source>
        <translation>Das aktive Korrekturmodell (die korrigierten 2D-Ansichten, die korrigierte Punktwolke und die Histogramme verwenden es); Ergebnisse werden je Bild und Modell aufbewahrt</translation>
    </message>
    <message>
        <source>Load...</source>
        <translation>Laden...</translation>
    </message>
    <message>
        <source>Load another model: a tofmpi model, a training checkpoint or TorchScript (Ctrl+M)</source>
        <translation>Weiteres Modell laden: ein tofmpi-Modell, einen Trainings-Checkpoint oder TorchScript (Strg+M)</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Unload the active model</source>
        <translation>Das aktive Modell entladen</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <source>Run the active model on this frame (M)</source>
        <translation>Das aktive Modell auf diesem Bild ausführen (M)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Cancel the run in progress (its result is dropped)</source>
        <translation>Den laufenden Durchlauf abbrechen (sein Ergebnis wird verworfen)</translation>
    </message>
    <message>
        <source>(no model: Load...)</source>
        <translation>(kein Modell: Laden...)</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::ModelRunner</name>
    <message>
        <source>%1 runs in float: %2</source>
        <translation>%1 rechnet in float: %2</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::OverviewChart</name>
    <message>
        <source>Floor RMS raw (mm)</source>
        <translation>Boden-RMS roh (mm)</translation>
    </message>
    <message>
        <source>Floor RMS ground truth (mm)</source>
        <translation>Boden-RMS Ground Truth (mm)</translation>
    </message>
    <message>
        <source>Tight inliers (%)</source>
        <translation>Enge Inlier (%)</translation>
    </message>
    <message>
        <source>Fill rate (%)</source>
        <translation>Füllrate (%)</translation>
    </message>
    <message>
        <source>Loose vs tight normal (°)</source>
        <translation>Weite vs. enge Normale (°)</translation>
    </message>
    <message>
        <source>Floor axis pitch (°)</source>
        <translation>Neigung der Bodenachse (°)</translation>
    </message>
    <message>
        <source>Floor axis roll (°)</source>
        <translation>Rollwinkel der Bodenachse (°)</translation>
    </message>
    <message>
        <source>Multipath estimate (mm)</source>
        <translation>Mehrwege-Schätzung (mm)</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Warnungen</translation>
    </message>
    <message>
        <source>The quality drawn over the frame index; click a point to go to its frame, drag along the frames to list a range in the frame table</source>
        <translation>Die Qualität über dem Bildindex; Klick auf einen Punkt springt zu seinem Bild, Ziehen entlang der Bilder listet einen Bereich in der Bildtabelle</translation>
    </message>
    <message>
        <source>All frames</source>
        <translation>Alle Bilder</translation>
    </message>
    <message>
        <source>List every frame again</source>
        <translation>Wieder alle Bilder listen</translation>
    </message>
    <message>
        <source>shown</source>
        <translation>gezeigt</translation>
    </message>
    <message>
        <source>frames %1–%2 listed</source>
        <translation>Bilder %1–%2 gelistet</translation>
    </message>
    <message>
        <source>Model error on the floor (mm)</source>
        <translation>Modellfehler auf dem Boden (mm)</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::ParameterPanel</name>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1: pitch %2°, roll %3°</source>
        <translation>%1: Neigung %2°, Rollwinkel %3°</translation>
    </message>
    <message>
        <source>Auto (from the frame)</source>
        <translation>Automatisch (aus dem Bild)</translation>
    </message>
    <message>
        <source>Camera above the floor</source>
        <translation>Kamera über dem Boden</translation>
    </message>
    <message>
        <source>Camera pitch and roll</source>
        <translation>Neigung und Rollwinkel der Kamera</translation>
    </message>
    <message>
        <source>Camera pitch, down positive: editing it sets the floor axis yourself</source>
        <translation>Kameraneigung, nach unten positiv: wer sie ändert, legt die Bodenachse selbst fest</translation>
    </message>
    <message>
        <source>Camera roll, right side up positive: editing it sets the floor axis yourself</source>
        <translation>Rollwinkel der Kamera, rechte Seite oben positiv: wer ihn ändert, legt die Bodenachse selbst fest</translation>
    </message>
    <message>
        <source>Camera −Y (reference code)</source>
        <translation>Kamera −Y (Referenzcode)</translation>
    </message>
    <message>
        <source>Floor axis</source>
        <translation>Bodenachse</translation>
    </message>
    <message>
        <source>The recording&apos;s</source>
        <translation>Die der Aufnahme</translation>
    </message>
    <message>
        <source>Where the floor&apos;s normal comes from: estimated in each frame, the camera&apos;s pitch and roll as you set them, the camera&apos;s −Y, or the recording&apos;s (one consensus of its frames, estimated once and kept in the review project)</source>
        <translation>Woher die Bodennormale kommt: in jedem Bild geschätzt, aus Neigung und Rollwinkel der Kamera, wie Sie sie einstellen, die −Y-Achse der Kamera oder die der Aufnahme (ein Konsens ihrer Bilder, einmal geschätzt und im Review-Projekt gespeichert)</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>Rollwinkel</translation>
    </message>
    <message>
        <source>Ground-truth parameters</source>
        <translation>Ground-Truth-Parameter</translation>
    </message>
    <message>
        <source>custom</source>
        <translation>benutzerdefiniert</translation>
    </message>
    <message>
        <source>paper: the paper&apos;s numbers (cm) with the robust engine; reference: what the public reference code runs. The camera pitch is kept.</source>
        <translation>paper: die Werte der Veröffentlichung (cm) mit der robusten Engine; reference: das, was der öffentliche Referenzcode ausführt. Die Kameraneigung bleibt erhalten.</translation>
    </message>
    <message>
        <source>robust: MPI-aware refinement; plain: the method as the paper writes it; reference: PCL, as the reference code</source>
        <translation>robust: MPI-bewusste Verfeinerung; plain: die Methode, wie die Veröffentlichung sie beschreibt; reference: PCL, wie im Referenzcode</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Stage 1: points within this distance of the loose plane</source>
        <translation>Stufe 1: Punkte innerhalb dieses Abstands zur lockeren Ebene</translation>
    </message>
    <message>
        <source>Stage 2: points within this distance of the tight plane</source>
        <translation>Stufe 2: Punkte innerhalb dieses Abstands zur strengen Ebene</translation>
    </message>
    <message>
        <source>Stage 1: the plane normal within this angle of the floor axis</source>
        <translation>Stufe 1: Ebenennormale innerhalb dieses Winkels zur Bodenachse</translation>
    </message>
    <message>
        <source>Stage 2: the plane normal within this angle of the floor axis</source>
        <translation>Stufe 2: Ebenennormale innerhalb dieses Winkels zur Bodenachse</translation>
    </message>
    <message>
        <source>RANSAC hypotheses per stage at most (it stops earlier once the success probability is reached)</source>
        <translation>Höchstzahl der RANSAC-Hypothesen pro Stufe (bricht früher ab, sobald die Erfolgswahrscheinlichkeit erreicht ist)</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source>Loose threshold</source>
        <translation>Lockere Schwelle</translation>
    </message>
    <message>
        <source>Loose angle</source>
        <translation>Lockerer Winkel</translation>
    </message>
    <message>
        <source>Tight threshold</source>
        <translation>Strenge Schwelle</translation>
    </message>
    <message>
        <source>Tight angle</source>
        <translation>Strenger Winkel</translation>
    </message>
    <message>
        <source>Camera pitch</source>
        <translation>Kameraneigung</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Neu</translation>
    </message>
    <message>
        <source>Draw a new random seed (the result depends on it; it is saved with the frame)</source>
        <translation>Neuen Zufalls-Seed ziehen (das Ergebnis hängt davon ab; er wird mit dem Bild gespeichert)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <source>Copy from previous</source>
        <translation>Vom vorherigen kopieren</translation>
    </message>
    <message>
        <source>Use the parameters of the previous frame (P)</source>
        <translation>Die Parameter des vorherigen Bildes verwenden (P)</translation>
    </message>
    <message>
        <source>Apply to following</source>
        <translation>Auf folgende anwenden</translation>
    </message>
    <message>
        <source>Give the following frames these parameters</source>
        <translation>Den folgenden Bildern diese Parameter zuweisen</translation>
    </message>
    <message>
        <source>Use defaults</source>
        <translation>Standard verwenden</translation>
    </message>
    <message>
        <source>Forget this frame&apos;s own parameters</source>
        <translation>Die eigenen Parameter dieses Bildes verwerfen</translation>
    </message>
    <message>
        <source>Make defaults</source>
        <translation>Als Standard festlegen</translation>
    </message>
    <message>
        <source>Make these the project&apos;s defaults, used by every frame without its own parameters</source>
        <translation>Diese Werte als Projektstandards festlegen; sie gelten für jedes Bild ohne eigene Parameter</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>bereit</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>wird berechnet…</translation>
    </message>
    <message>
        <source>This frame has its own parameters.</source>
        <translation>Dieses Bild hat eigene Parameter.</translation>
    </message>
    <message>
        <source>This frame uses the project&apos;s defaults.</source>
        <translation>Dieses Bild verwendet die Projektstandards.</translation>
    </message>
    <message>
        <source>No ground truth: %1</source>
        <translation>Keine Ground Truth: %1</translation>
    </message>
    <message>
        <source>Loose inliers</source>
        <translation>Lockere Inlier</translation>
    </message>
    <message>
        <source>Tight inliers</source>
        <translation>Strenge Inlier</translation>
    </message>
    <message>
        <source>Floor pixels</source>
        <translation>Bodenpixel</translation>
    </message>
    <message>
        <source>Changed pixels</source>
        <translation>Geänderte Pixel</translation>
    </message>
    <message>
        <source>Floor RMS raw</source>
        <translation>Boden-RMS roh</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Floor RMS ground truth</source>
        <translation>Boden-RMS Ground Truth</translation>
    </message>
    <message>
        <source>Fill rate</source>
        <translation>Füllrate</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Loose vs tight normal</source>
        <translation>Normale locker vs. streng</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Engine</source>
        <translation>Engine</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Request to view</source>
        <translation>Anfrage bis Anzeige</translation>
    </message>
    <message>
        <source>No result yet.</source>
        <translation>Noch kein Ergebnis.</translation>
    </message>
    <message>
        <source>up to date</source>
        <translation>aktuell</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::TrainDialog</name>
    <message>
        <source>Train on accepted frames</source>
        <translation>Mit angenommenen Bildern trainieren</translation>
    </message>
    <message>
        <source>Quick: a useful model in about 10 minutes on 2 cores</source>
        <translation>Schnell: ein brauchbares Modell in etwa 10 Minuten auf 2 Kernen</translation>
    </message>
    <message>
        <source>Custom: train&apos;s defaults with the epochs below</source>
        <translation>Eigene: die Vorgaben von train mit den Epochen unten</translation>
    </message>
    <message>
        <source>Quick stands for --preset quick: residual head, 320x256 random crops, lr 1e-4 then 1e-5 after epoch 60, 90 epochs, gradients clipped at 1</source>
        <translation>Schnell steht für --preset quick: Residual-Kopf, zufällige Ausschnitte 320x256, lr 1e-4, ab Epoche 60 1e-5, 90 Epochen, Gradienten bei 1 begrenzt</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <source>Epochs</source>
        <translation>Epochen</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Training ends after the epoch past which the next would not fit in this time</source>
        <translation>Das Training endet nach der Epoche, nach der die nächste nicht mehr in diese Zeit passen würde</translation>
    </message>
    <message>
        <source>Time limit</source>
        <translation>Zeitlimit</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <source>Depth and active brightness (AB)</source>
        <translation>Tiefe und aktive Helligkeit (AB)</translation>
    </message>
    <message>
        <source>What the model sees; multipath depends on the albedo, which the AB image shows</source>
        <translation>Was das Modell sieht; Mehrwege-Interferenz hängt von der Albedo ab, die das AB-Bild zeigt</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <source>Synthetic rooms rendered through this recording&apos;s camera, added to the training frames (their exact geometry is the target)</source>
        <translation>Synthetische Räume, durch die Kamera dieser Aufnahme gerendert, zu den Trainingsbildern hinzugefügt (Ziel ist ihre exakte Geometrie)</translation>
    </message>
    <message>
        <source>physical multipath</source>
        <translation>physikalische Mehrwege-Interferenz</translation>
    </message>
    <message>
        <source>heuristic multipath</source>
        <translation>heuristische Mehrwege-Interferenz</translation>
    </message>
    <message>
        <source>Synthetic frames</source>
        <translation>Synthetische Bilder</translation>
    </message>
    <message>
        <source>CPU threads</source>
        <translation>CPU-Threads</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>Model file</source>
        <translation>Modelldatei</translation>
    </message>
    <message>
        <source>The same run from a shell (after tofmpi export-dataset PROJECT --out MODEL.dataset)</source>
        <translation>Derselbe Lauf in einer Shell (nach tofmpi export-dataset PROJECT --out MODEL.dataset)</translation>
    </message>
    <message>
        <source>Not started.</source>
        <translation>Nicht gestartet.</translation>
    </message>
    <message>
        <source>Loss per epoch</source>
        <translation>Verlust pro Epoche</translation>
    </message>
    <message>
        <source>training</source>
        <translation>Training</translation>
    </message>
    <message>
        <source>validation (held-out accepted frames)</source>
        <translation>Validierung (zurückgehaltene angenommene Bilder)</translation>
    </message>
    <message>
        <source>epoch</source>
        <translation>Epoche</translation>
    </message>
    <message>
        <source>loss</source>
        <translation>Verlust</translation>
    </message>
    <message>
        <source>&amp;Train</source>
        <translation>&amp;Trainieren</translation>
    </message>
    <message>
        <source>&amp;Stop and keep</source>
        <translation>&amp;Stoppen und behalten</translation>
    </message>
    <message>
        <source>End after the current epoch and write the model as it is then</source>
        <translation>Nach der laufenden Epoche enden und das Modell in diesem Stand schreiben</translation>
    </message>
    <message>
        <source>&amp;Cancel run</source>
        <translation>Lauf a&amp;bbrechen</translation>
    </message>
    <message>
        <source>Abandon the run: no model is written (the weights so far stay in MODEL.ckpt)</source>
        <translation>Den Lauf aufgeben: kein Modell wird geschrieben (die bisherigen Gewichte bleiben in MODEL.ckpt)</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Stopping after this epoch...</source>
        <translation>Stoppt nach dieser Epoche...</translation>
    </message>
    <message>
        <source>Cancelling...</source>
        <translation>Wird abgebrochen...</translation>
    </message>
    <message>
        <source>Models (*.model);;All files (*)</source>
        <translation>Modelle (*.model);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Done: %1 written after %2 epochs, and loaded into the model list.</source>
        <translation>Fertig: %1 nach %2 Epochen geschrieben und in die Modellliste geladen.</translation>
    </message>
    <message>
        <source>This recording has no review project (it could not be opened), so there are no accepted frames to train on.</source>
        <translation>Diese Aufnahme hat kein Prüfprojekt (es konnte nicht geöffnet werden), daher gibt es keine angenommenen Bilder zum Trainieren.</translation>
    </message>
    <message>
        <source>No frame of this project is accepted yet. Accept the frames whose ground truth is right (A), then train on them here.</source>
        <translation>In diesem Projekt ist noch kein Bild angenommen. Nehmen Sie die Bilder, deren Ground Truth stimmt, an (A), und trainieren Sie dann hier damit.</translation>
    </message>
    <message>
        <source>Trains a correction model on the accepted frames of this project (%1), with their ground truth as the target; one frame in three is held out for validation. It runs as its own process: go on reviewing meanwhile.</source>
        <translation>Trainiert ein Korrekturmodell mit den angenommenen Bildern dieses Projekts (%1), mit ihrer Ground Truth als Ziel; jedes dritte Bild wird zur Validierung zurückgehalten. Es läuft als eigener Prozess: prüfen Sie währenddessen weiter.</translation>
    </message>
    <message>
        <source>%1 exists. Replace it?</source>
        <translation>%1 existiert. Ersetzen?</translation>
    </message>
    <message>
        <source>Exporting the accepted frames to %1...</source>
        <translation>Die angenommenen Bilder werden nach %1 exportiert...</translation>
    </message>
    <message>
        <source>Exporting the accepted frames: %1 of %2</source>
        <translation>Export der angenommenen Bilder: %1 von %2</translation>
    </message>
    <message>
        <source>Reading the training frames: %1 of %2</source>
        <translation>Trainingsbilder werden gelesen: %1 von %2</translation>
    </message>
    <message>
        <source>Epoch %1 of %2, step %3 of %4: loss %5, %6 elapsed, about %7 left</source>
        <translation>Epoche %1 von %2, Schritt %3 von %4: Verlust %5, %6 vergangen, noch etwa %7</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::TrainJob</name>
    <message>
        <source>A training run is in progress.</source>
        <translation>Ein Trainingslauf ist im Gange.</translation>
    </message>
    <message>
        <source>The review project %1 does not exist (review some frames first).</source>
        <translation>Das Prüfprojekt %1 existiert nicht (prüfen Sie zuerst einige Bilder).</translation>
    </message>
    <message>
        <source>No model file was given.</source>
        <translation>Es wurde keine Modelldatei angegeben.</translation>
    </message>
    <message>
        <source>%1 exists: choose another model name, or remove it.</source>
        <translation>%1 existiert: wählen Sie einen anderen Modellnamen oder entfernen Sie es.</translation>
    </message>
    <message>
        <source>Cancelled while exporting the accepted frames: nothing was trained.</source>
        <translation>Beim Export der angenommenen Bilder abgebrochen: nichts wurde trainiert.</translation>
    </message>
    <message>
        <source>No accepted frame could be exported (%1 failed).</source>
        <translation>Kein angenommenes Bild konnte exportiert werden (%1 fehlgeschlagen).</translation>
    </message>
    <message>
        <source>Exporting the accepted frames failed: %1</source>
        <translation>Der Export der angenommenen Bilder ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>%1 accepted frames could not be exported and are left out (see %2/manifest.json).
</source>
        <translation>%1 angenommene Bilder konnten nicht exportiert werden und fehlen (siehe %2/manifest.json).
</translation>
    </message>
    <message>
        <source>%1 could not be started: %2</source>
        <translation>%1 konnte nicht gestartet werden: %2</translation>
    </message>
    <message>
        <source>Cancelled after %1 epochs: no model was written; the weights so far are in %2.ckpt (tofmpi train --resume goes on from them).</source>
        <translation>Nach %1 Epochen abgebrochen: kein Modell geschrieben; die bisherigen Gewichte sind in %2.ckpt (tofmpi train --resume setzt dort fort).</translation>
    </message>
    <message>
        <source>Cancelled: no model was written.</source>
        <translation>Abgebrochen: kein Modell geschrieben.</translation>
    </message>
    <message>
        <source>Training crashed: %1</source>
        <translation>Das Training ist abgestürzt: %1</translation>
    </message>
    <message>
        <source>Training failed (exit %1): %2</source>
        <translation>Das Training ist fehlgeschlagen (Exit %1): %2</translation>
    </message>
</context>
</TS>
