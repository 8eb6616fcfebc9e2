<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ro">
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
        <translation>Gri</translation>
    </message>
    <message>
        <source>Diverging</source>
        <translation>Divergentă</translation>
    </message>
</context>
<context>
    <name>HistogramDialog</name>
    <message>
        <source>raw</source>
        <translation>brut</translation>
    </message>
    <message>
        <source>ground truth</source>
        <translation>adevăr de referință</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>corectat</translation>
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
        <translation>în așteptare</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>acceptat</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>respins</translation>
    </message>
    <message>
        <source>flagged</source>
        <translation>marcat</translation>
    </message>
    <message>
        <source>Synthesizing the sample recording...</source>
        <translation>Se sintetizează înregistrarea de exemplu...</translation>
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
        <translation>cadrul %1</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>accept</source>
        <translation>acceptare</translation>
    </message>
    <message>
        <source>reject</source>
        <translation>respingere</translation>
    </message>
    <message>
        <source>flag</source>
        <translation>marcare</translation>
    </message>
    <message>
        <source>note</source>
        <translation>notă</translation>
    </message>
    <message>
        <source>reset</source>
        <translation>resetare</translation>
    </message>
    <message>
        <source>undo %1</source>
        <translation>anulare %1</translation>
    </message>
    <message>
        <source>redo %1</source>
        <translation>refacere %1</translation>
    </message>
    <message>
        <source>accept by rule</source>
        <translation>acceptare după regulă</translation>
    </message>
    <message>
        <source>reject by rule</source>
        <translation>respingere după regulă</translation>
    </message>
    <message>
        <source>flag by rule</source>
        <translation>marcare după regulă</translation>
    </message>
</context>
<context>
    <name>Translations</name>
    <message>
        <source>unknown language &apos;%1&apos; (en, de, ro or system)</source>
        <translation>limbă necunoscută „%1” (en, de, ro sau system)</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::AboutDialog</name>
    <message>
        <source>Qt %1 (built with %2)</source>
        <translation>Qt %1 (compilat cu %2)</translation>
    </message>
    <message>
        <source>About tofmpi studio</source>
        <translation>Despre tofmpi studio</translation>
    </message>
    <message>
        <source>Ground truth for ToF multipath planar correction</source>
        <translation>Adevăr de referință pentru corecția planară multipath a camerelor ToF</translation>
    </message>
    <message>
        <source>&lt;p&gt;tofmpi turns raw Time-of-Flight recordings into vetted ground truth for multipath (MPI) planar correction, and shows what a correction network does to them.&lt;/p&gt;&lt;p&gt;It implements the method of &lt;i&gt;MPI Planar Correction of Pulse Based ToF Cameras&lt;/i&gt; (Pop and Tamas, 2022): the floor is fitted with two-stage RANSAC, its loose inliers are projected onto the tight plane and re-projected into a ground-truth depth image; a Feature Pyramid Network trained with the paper&apos;s 3D point-cloud loss corrects depth.&lt;/p&gt;&lt;p&gt;Curators review each frame here; batch jobs use the &lt;tt&gt;tofmpi&lt;/tt&gt; command (see &lt;tt&gt;man tofmpi&lt;/tt&gt;).&lt;/p&gt;</source>
        <translation>&lt;p&gt;tofmpi transformă înregistrările Time-of-Flight brute în adevăr de referință verificat pentru corecția planară a interferenței multipath (MPI) și arată ce face o rețea de corecție cu acestea.&lt;/p&gt;&lt;p&gt;Implementează metoda din &lt;i&gt;MPI Planar Correction of Pulse Based ToF Cameras&lt;/i&gt; (Pop și Tamas, 2022): podeaua este ajustată cu RANSAC în două etape, inlierii ei largi sunt proiectați pe planul strict și reproiectați într-o imagine de adâncime de referință; o rețea Feature Pyramid Network, antrenată cu funcția de pierdere pe nori de puncte 3D din articol, corectează adâncimea.&lt;/p&gt;&lt;p&gt;Curatorii verifică aici fiecare cadru; procesările în lot folosesc comanda &lt;tt&gt;tofmpi&lt;/tt&gt; (vezi &lt;tt&gt;man tofmpi&lt;/tt&gt;).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About</source>
        <translation>Despre</translation>
    </message>
    <message>
        <source>&lt;p&gt;tofmpi studio %1 runs on:&lt;/p&gt;</source>
        <translation>&lt;p&gt;tofmpi studio %1 rulează pe:&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Libraries</source>
        <translation>Biblioteci</translation>
    </message>
    <message>
        <source>&lt;p&gt;tofmpi is free software under the MIT licence:&lt;/p&gt;</source>
        <translation>&lt;p&gt;tofmpi este software liber, sub licența MIT:&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Licence</source>
        <translation>Licență</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::CameraDialog</name>
    <message>
        <source>Camera intrinsics</source>
        <translation>Parametri intrinseci ai camerei</translation>
    </message>
    <message>
        <source>(edit values)</source>
        <translation>(editare valori)</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Presetare</translation>
    </message>
    <message>
        <source>Focal length fx</source>
        <translation>Distanță focală fx</translation>
    </message>
    <message>
        <source>Focal length fy</source>
        <translation>Distanță focală fy</translation>
    </message>
    <message>
        <source>Principal point cx</source>
        <translation>Punct principal cx</translation>
    </message>
    <message>
        <source>Principal point cy</source>
        <translation>Punct principal cy</translation>
    </message>
    <message>
        <source>Z (along the optical axis)</source>
        <translation>Z (de-a lungul axei optice)</translation>
    </message>
    <message>
        <source>Radial (along the pixel ray)</source>
        <translation>Radial (de-a lungul razei pixelului)</translation>
    </message>
    <message>
        <source>Depth measures</source>
        <translation>Adâncimea măsoară</translation>
    </message>
    <message>
        <source>Lens distortion</source>
        <translation>Distorsiunea obiectivului</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Niciuna</translation>
    </message>
    <message>
        <source>Brown-Conrady (k1 k2 p1 p2 k3)</source>
        <translation>Brown-Conrady (k1 k2 p1 p2 k3)</translation>
    </message>
    <message>
        <source>Rational (k1-k6, p1 p2)</source>
        <translation>Rațional (k1-k6, p1 p2)</translation>
    </message>
    <message>
        <source>Undistort when back-projecting (off: coefficients are metadata, the depth is already undistorted)</source>
        <translation>Elimină distorsiunea la retroproiecție (dezactivat: coeficienții sunt doar metadate, adâncimea este deja fără distorsiuni)</translation>
    </message>
    <message>
        <source>Save as the recording&apos;s sidecar (%1)</source>
        <translation>Salvează ca fișier însoțitor al înregistrării (%1)</translation>
    </message>
    <message>
        <source>Current source: %1 (%2)</source>
        <translation>Sursa curentă: %1 (%2)</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::CloudPanel</name>
    <message>
        <source>Raw cloud</source>
        <translation>Nor brut</translation>
    </message>
    <message>
        <source>Ground-truth cloud</source>
        <translation>Nor de referință</translation>
    </message>
    <message>
        <source>Both: GT floor over raw</source>
        <translation>Ambele: podea GT peste brut</translation>
    </message>
    <message>
        <source>Which cloud the 3D view shows (G cycles)</source>
        <translation>Ce nor de puncte afișează vederea 3D (G comută ciclic)</translation>
    </message>
    <message>
        <source>Colour by depth</source>
        <translation>Colorare după adâncime</translation>
    </message>
    <message>
        <source>Colour by inlier class</source>
        <translation>Colorare după clasa inlierilor</translation>
    </message>
    <message>
        <source>Colour by multipath estimate</source>
        <translation>Colorare după estimarea multipath</translation>
    </message>
    <message>
        <source>Planes</source>
        <translation>Plane</translation>
    </message>
    <message>
        <source>The loose (orange) and tight (green) planes as patches</source>
        <translation>Planul larg (portocaliu) și cel strict (verde) ca suprafețe</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Resetează vederea</translation>
    </message>
    <message>
        <source>Look from the sensor again (Ctrl+R)</source>
        <translation>Privește din nou din poziția senzorului (Ctrl+R)</translation>
    </message>
    <message>
        <source>3D</source>
        <translation>3D</translation>
    </message>
    <message>
        <source>Corrected beside</source>
        <translation>Corectat alături</translation>
    </message>
    <message>
        <source>The correction model&apos;s cloud in a second view with the same camera (B)</source>
        <translation>Norul de puncte al modelului de corecție într-o a doua vedere, cu aceeași cameră (B)</translation>
    </message>
    <message>
        <source>Corrected (model)</source>
        <translation>Corectat (model)</translation>
    </message>
    <message>
        <source>Model B</source>
        <translation>Modelul B</translation>
    </message>
    <message>
        <source>Colour by correction (GT − raw)</source>
        <translation>Colorare după corecție (GT − brut)</translation>
    </message>
    <message>
        <source>Inlier classes: green tight, cyan rectified floor, orange loose only. Correction: blue where the ground truth is nearer than the raw depth, red where farther</source>
        <translation>Clase de inlieri: verde strânși, cyan podeaua rectificată, portocaliu doar largi. Corecție: albastru unde referința e mai aproape decât adâncimea brută, roșu unde e mai departe</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::DepthPanel</name>
    <message>
        <source>Colour map of the depth images</source>
        <translation>Harta de culori a imaginilor de adâncime</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>Adevăr de referință</translation>
    </message>
    <message>
        <source>Difference GT − raw</source>
        <translation>Diferență GT − brut</translation>
    </message>
    <message>
        <source>Corrected (model)</source>
        <translation>Corectat (model)</translation>
    </message>
    <message>
        <source>Corrected − raw</source>
        <translation>Corectat − brut</translation>
    </message>
    <message>
        <source>Corrected − GT</source>
        <translation>Corectat − GT</translation>
    </message>
    <message>
        <source>Multipath estimate</source>
        <translation>Estimare multipath</translation>
    </message>
    <message>
        <source>Multipath estimate (physical mode, mm)</source>
        <translation>Estimare multipath (mod fizic, mm)</translation>
    </message>
    <message>
        <source>%1: the physical mode estimates it (Parameters: Mode)</source>
        <translation>%1: o estimează doar modul fizic (Parametri: Mod)</translation>
    </message>
    <message>
        <source>What the second view shows</source>
        <translation>Ce afișează a doua vedere</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>Alăturat</translation>
    </message>
    <message>
        <source>Off: one view, T toggles raw and ground truth</source>
        <translation>Dezactivat: o singură vedere, T comută între brut și adevăr de referință</translation>
    </message>
    <message>
        <source>+ Corrected</source>
        <translation>+ Corectat</translation>
    </message>
    <message>
        <source>A third view with the model&apos;s corrected depth: raw | second view | corrected (J)</source>
        <translation>O a treia vedere cu adâncimea corectată de model: brut | a doua vedere | corectat (J)</translation>
    </message>
    <message>
        <source>2D</source>
        <translation>2D</translation>
    </message>
    <message>
        <source>Loose</source>
        <translation>Larg</translation>
    </message>
    <message>
        <source>Tight</source>
        <translation>Strict</translation>
    </message>
    <message>
        <source>Changed</source>
        <translation>Modificat</translation>
    </message>
    <message>
        <source>Loose inliers of stage 1 (1)</source>
        <translation>Inlierii largi din etapa 1 (1)</translation>
    </message>
    <message>
        <source>Tight inliers of stage 2 (2)</source>
        <translation>Inlierii stricți din etapa 2 (2)</translation>
    </message>
    <message>
        <source>Pixels the ground truth changed (3)</source>
        <translation>Pixelii modificați de adevărul de referință (3)</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>Brut</translation>
    </message>
    <message>
        <source>Corrected: no model result (Model &gt; Load model)</source>
        <translation>Corectat: niciun rezultat al modelului (Model &gt; Încarcă modelul)</translation>
    </message>
    <message>
        <source>Difference GT − raw (changed pixels)</source>
        <translation>Diferență GT − brut (pixeli modificați)</translation>
    </message>
    <message>
        <source>%1: no model result (Model &gt; Load model)</source>
        <translation>%1: niciun rezultat al modelului (Model &gt; Încarcă modelul)</translation>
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
        <translation>%1 (rulează...)</translation>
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
        <translation>%1, %2: fără adâncime</translation>
    </message>
    <message>
        <source>%1, %2: no value</source>
        <translation>%1, %2: fără valoare</translation>
    </message>
    <message>
        <source>No image</source>
        <translation>Nicio imagine</translation>
    </message>
    <message>
        <source>%1: no image</source>
        <translation>%1: nicio imagine</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::Filmstrip</name>
    <message>
        <source>The frames around the one shown (a bar in each status&apos;s colour); click to go to one, the wheel scrolls</source>
        <translation>Cadrele din jurul celui afișat (o bară în culoarea stării); clic pentru a merge la unul, rotița derulează</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::FrameBrowser</name>
    <message>
        <source>All frames</source>
        <translation>Toate cadrele</translation>
    </message>
    <message>
        <source>Next pending</source>
        <translation>Următorul în așteptare</translation>
    </message>
    <message>
        <source>Jump to the next pending frame (Shift+Right)</source>
        <translation>Salt la următorul cadru în așteptare (Shift+Dreapta)</translation>
    </message>
    <message>
        <source>No review project</source>
        <translation>Niciun proiect de verificare</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; frames: &lt;span style=&apos;color:%6&apos;&gt;%2 pending&lt;/span&gt;, &lt;span style=&apos;color:%7&apos;&gt;%3 accepted&lt;/span&gt;, &lt;span style=&apos;color:%8&apos;&gt;%4 rejected&lt;/span&gt;, &lt;span style=&apos;color:%9&apos;&gt;%5 flagged&lt;/span&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; cadre: &lt;span style=&apos;color:%6&apos;&gt;%2 în așteptare&lt;/span&gt;, &lt;span style=&apos;color:%7&apos;&gt;%3 acceptate&lt;/span&gt;, &lt;span style=&apos;color:%8&apos;&gt;%4 respinse&lt;/span&gt;, &lt;span style=&apos;color:%9&apos;&gt;%5 marcate&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Conflicts</source>
        <translation>Conflicte</translation>
    </message>
    <message>
        <source>Show the frames of a status, or the conflicts of a merged project</source>
        <translation>Arată cadrele unei stări sau conflictele unui proiect combinat</translation>
    </message>
    <message>
        <source>Rule, e.g. floor_rms_after_mm &lt; 2 &amp;&amp; warnings == 0</source>
        <translation>Regulă, de ex. floor_rms_after_mm &lt; 2 &amp;&amp; warnings == 0</translation>
    </message>
    <message>
        <source>Apply to pending</source>
        <translation>Aplică celor în așteptare</translation>
    </message>
    <message>
        <source>Accept, reject or flag the pending frames that match the rule, as one undoable step</source>
        <translation>Acceptă, respinge sau marchează cadrele în așteptare care respectă regula, ca un singur pas reversibil</translation>
    </message>
    <message>
        <source>Accept matching pending frames…</source>
        <translation>Acceptă cadrele în așteptare potrivite…</translation>
    </message>
    <message>
        <source>Reject matching pending frames…</source>
        <translation>Respinge cadrele în așteptare potrivite…</translation>
    </message>
    <message>
        <source>Flag matching pending frames…</source>
        <translation>Marchează cadrele în așteptare potrivite…</translation>
    </message>
    <message>
        <source>quality %v / %m</source>
        <translation>calitate %v / %m</translation>
    </message>
    <message>
        <source>Scan quality</source>
        <translation>Calculează calitatea</translation>
    </message>
    <message>
        <source>Compute the ground-truth quality of every frame that has none, or one made with other parameters (in the background, kept in the review project)</source>
        <translation>Calculează calitatea adevărului de referință pentru fiecare cadru care nu are una sau are una făcută cu alți parametri (în fundal, păstrată în proiectul de revizuire)</translation>
    </message>
    <message>
        <source>Conflicts (%1)</source>
        <translation>Conflicte (%1)</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) match</source>
        <translation>
            <numerusform>%n cadru se potrivește</numerusform>
            <numerusform>%n cadre se potrivesc</numerusform>
            <numerusform>%n de cadre se potrivesc</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n of them pending</source>
        <translation>
            <numerusform>%n dintre ele în așteptare</numerusform>
            <numerusform>%n dintre ele în așteptare</numerusform>
            <numerusform>%n dintre ele în așteptare</numerusform>
        </translation>
    </message>
    <message>
        <source>(%1 of %2 frames have a quality yet)</source>
        <translation>(%1 din %2 cadre au deja o calitate)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Frame %1 was a conflict of the merge:&lt;/b&gt; %2</source>
        <translation>&lt;b&gt;Cadrul %1 a fost un conflict al combinării:&lt;/b&gt; %2</translation>
    </message>
    <message>
        <source>Decided since: %1</source>
        <translation>Decis de atunci: %1</translation>
    </message>
    <message>
        <source>Cancel scan</source>
        <translation>Anulează calculul</translation>
    </message>
    <message>
        <source>model %v / %m</source>
        <translation>model %v / %m</translation>
    </message>
    <message>
        <source>The loaded model&apos;s error against the ground truth of every frame, measured in the background while the studio is idle and kept in the review project</source>
        <translation>Eroarea modelului încărcat față de ground truth pentru fiecare cadru, măsurată în fundal cât timp studioul este liber și păstrată în proiectul de revizuire</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Anulează</translation>
    </message>
    <message>
        <source>Stop measuring the model (what was measured is kept)</source>
        <translation>Oprește măsurarea modelului (ce s-a măsurat se păstrează)</translation>
    </message>
    <message>
        <source>Show only the frames whose quality matches a rule, in the --accept-if grammar of batch-gt: NAME OP NUMBER joined by &amp;&amp;; names: %1 (model_*: the loaded model&apos;s error). A frame with a warning matches only a rule with a clause on warnings.</source>
        <translation>Afișează doar cadrele a căror calitate respectă o regulă, în gramatica --accept-if a batch-gt: NUME OP NUMĂR unite prin &amp;&amp;; nume: %1 (model_*: eroarea modelului încărcat). Un cadru cu un avertisment respectă doar o regulă cu o condiție pe warnings.</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::FrameTableModel</name>
    <message>
        <source>%1 by %2 at %3</source>
        <translation>%1 de %2 la %3</translation>
    </message>
    <message>
        <source>own</source>
        <translation>proprii</translation>
    </message>
    <message>
        <source>This frame has its own parameters</source>
        <translation>Acest cadru are parametri proprii</translation>
    </message>
    <message>
        <source>Project defaults</source>
        <translation>Valorile implicite ale proiectului</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>eșuat</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Cadru</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Stare</translation>
    </message>
    <message>
        <source>Params</source>
        <translation>Parametri</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Notă</translation>
    </message>
    <message>
        <source>Made with other parameters than the frame&apos;s; the quality scan makes it again.</source>
        <translation>Făcut cu alți parametri decât ai cadrului; calculul calității îl reface.</translation>
    </message>
    <message>
        <source>Tight inliers, % of the valid points (inlier_fraction)</source>
        <translation>Inlieri strânși, % din punctele valide (inlier_fraction)</translation>
    </message>
    <message>
        <source>Floor RMS of the raw depth against the ground-truth plane, mm</source>
        <translation>RMS-ul podelei al adâncimii brute față de planul de referință, mm</translation>
    </message>
    <message>
        <source>Floor RMS of the ground truth, mm</source>
        <translation>RMS-ul podelei al adevărului de referință, mm</translation>
    </message>
    <message>
        <source>Floor pixels that got a ground truth, %</source>
        <translation>Pixeli de podea care au primit o referință, %</translation>
    </message>
    <message>
        <source>Angle between the loose and the tight plane&apos;s normal, degrees</source>
        <translation>Unghiul dintre normala planului larg și a celui strâns, grade</translation>
    </message>
    <message>
        <source>The floor axis&apos;s pitch, degrees</source>
        <translation>Înclinarea axei podelei, grade</translation>
    </message>
    <message>
        <source>The floor axis&apos;s roll, degrees</source>
        <translation>Ruliul axei podelei, grade</translation>
    </message>
    <message>
        <source>Physical mode: the estimated multipath on the floor (median), mm</source>
        <translation>Modul fizic: multipath-ul estimat pe podea (mediană), mm</translation>
    </message>
    <message>
        <source>Warnings of the ground truth (what the engine cannot stand behind)</source>
        <translation>Avertismentele referinței (ce nu poate garanta motorul)</translation>
    </message>
    <message>
        <source>Inliers %</source>
        <translation>Inlieri %</translation>
    </message>
    <message>
        <source>Raw mm</source>
        <translation>Brut mm</translation>
    </message>
    <message>
        <source>GT mm</source>
        <translation>GT mm</translation>
    </message>
    <message>
        <source>Fill %</source>
        <translation>Umplere %</translation>
    </message>
    <message>
        <source>Normals °</source>
        <translation>Normale °</translation>
    </message>
    <message>
        <source>Pitch °</source>
        <translation>Înclinare °</translation>
    </message>
    <message>
        <source>Roll °</source>
        <translation>Ruliu °</translation>
    </message>
    <message>
        <source>MPI mm</source>
        <translation>MPI mm</translation>
    </message>
    <message>
        <source>Warn.</source>
        <translation>Avert.</translation>
    </message>
    <message numerus="yes">
        <source>%1: the floor %2 mm RMS from the ground truth (raw %3 mm) over %n pixel(s); all pixels %4 mm; inference %5 ms</source>
        <translation>
            <numerusform>%1: podeaua la %2 mm RMS de ground truth (brut %3 mm) pe %n pixel; toți pixelii %4 mm; inferență %5 ms</numerusform>
            <numerusform>%1: podeaua la %2 mm RMS de ground truth (brut %3 mm) pe %n pixeli; toți pixelii %4 mm; inferență %5 ms</numerusform>
            <numerusform>%1: podeaua la %2 mm RMS de ground truth (brut %3 mm) pe %n de pixeli; toți pixelii %4 mm; inferență %5 ms</numerusform>
        </translation>
    </message>
    <message>
        <source>Measured against a ground truth of other parameters than the frame&apos;s; the model scan measures it again.</source>
        <translation>Măsurată față de un ground truth cu alți parametri decât ai cadrului; scanarea modelului o măsoară din nou.</translation>
    </message>
    <message>
        <source>Model %1: RMS of its correction against the ground truth on the floor, mm (red: farther from it than the raw depth)</source>
        <translation>Modelul %1: RMS-ul corecției sale față de ground truth pe podea, mm (roșu: mai departe de el decât adâncimea brută)</translation>
    </message>
    <message>
        <source>Model mm</source>
        <translation>Model mm</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::HintsDialog</name>
    <message>
        <source>Getting started — tofmpi studio</source>
        <translation>Primii pași — tofmpi studio</translation>
    </message>
    <message>
        <source>Show these hints at start</source>
        <translation>Afișează aceste indicații la pornire</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Reviewing a recording&lt;/h3&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Open&lt;/b&gt; a recording with Ctrl+O, or drop it on the window. Its review project (&lt;tt&gt;.tofmpi.json&lt;/tt&gt;) is created beside it, or in &lt;tt&gt;~/.local/share/tofmpi/reviews/&lt;/tt&gt; when its folder is read-only, and every decision is saved at once.&lt;/li&gt;&lt;li&gt;The &lt;b&gt;2D panel&lt;/b&gt; shows the raw depth beside the ground truth; the &lt;b&gt;3D panel&lt;/b&gt; the point cloud with the fitted floor planes. Hover a pixel to see it in 3D; click a point in 3D to see it in 2D.&lt;/li&gt;&lt;li&gt;Tune the &lt;b&gt;loose and tight thresholds and angles&lt;/b&gt; in the ground-truth panel on the right; the fit updates live. Set the camera pitch first when the floor is not found.&lt;/li&gt;&lt;li&gt;Press &lt;b&gt;A&lt;/b&gt; to accept, &lt;b&gt;R&lt;/b&gt; to reject or &lt;b&gt;F&lt;/b&gt; to flag the frame; the studio steps to the next one. Ctrl+Z undoes.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Shift+Right&lt;/b&gt; jumps to the next pending frame; the frame list on the left shows each frame&apos;s status.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;F1 lists every shortcut. Model &amp;gt; Load model runs a correction model on the frames.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Verificarea unei înregistrări&lt;/h3&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Deschideți&lt;/b&gt; o înregistrare cu Ctrl+O sau trageți-o pe fereastră. Proiectul ei de verificare (&lt;tt&gt;.tofmpi.json&lt;/tt&gt;) este creat alături (sau în &lt;tt&gt;~/.local/share/tofmpi/reviews/&lt;/tt&gt;, dacă dosarul ei este protejat la scriere), iar fiecare decizie este salvată imediat.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Panoul 2D&lt;/b&gt; afișează adâncimea brută alături de adevărul de referință; &lt;b&gt;panoul 3D&lt;/b&gt;, norul de puncte cu planele de podea ajustate. Treceți cu mouse-ul peste un pixel pentru a-l vedea în 3D; faceți clic pe un punct în 3D pentru a-l vedea în 2D.&lt;/li&gt;&lt;li&gt;Reglați &lt;b&gt;pragurile și unghiurile largi și stricte&lt;/b&gt; în panoul Adevăr de referință din dreapta; ajustarea se actualizează imediat. Dacă podeaua nu este găsită, setați mai întâi înclinarea camerei.&lt;/li&gt;&lt;li&gt;Apăsați &lt;b&gt;A&lt;/b&gt; pentru a accepta, &lt;b&gt;R&lt;/b&gt; pentru a respinge sau &lt;b&gt;F&lt;/b&gt; pentru a marca cadrul; aplicația trece apoi la următorul. Ctrl+Z anulează decizia.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Shift+Dreapta&lt;/b&gt; sare la următorul cadru în așteptare; lista de cadre din stânga arată starea fiecărui cadru.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;F1 afișează toate comenzile rapide. Model &amp;gt; Încarcă modelul rulează un model de corecție pe cadre.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::HistogramDialog</name>
    <message>
        <source>Curvature-gradient histograms</source>
        <translation>Histograme ale gradientului de curbură</translation>
    </message>
    <message>
        <source>Each frame is measured on its ground truth&apos;s floor pixels, the same pixels for raw, ground truth and corrected, in their least-squares plane.</source>
        <translation>Fiecare cadru este măsurat pe pixelii podelei din adevărul de referință, aceiași pixeli pentru datele brute, adevărul de referință și corecție, în planul lor de cele mai mici pătrate.</translation>
    </message>
    <message>
        <source>Accepted frames</source>
        <translation>Cadre acceptate</translation>
    </message>
    <message>
        <source>All frames</source>
        <translation>Toate cadrele</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Interval</translation>
    </message>
    <message>
        <source>Compute</source>
        <translation>Calculează</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Anulează</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Cadre</translation>
    </message>
    <message>
        <source>Save PNG...</source>
        <translation>Salvează PNG...</translation>
    </message>
    <message>
        <source>Save SVG...</source>
        <translation>Salvează SVG...</translation>
    </message>
    <message>
        <source>Save CSV...</source>
        <translation>Salvează CSV...</translation>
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
        <translation>Salvează histogramele</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Închide</translation>
    </message>
    <message>
        <source>%1: mean %2, std %3 (%4 frames)</source>
        <translation>%1: medie %2, abatere std. %3 (%4 cadre)</translation>
    </message>
    <message>
        <source>curvature gradient (bin centres)</source>
        <translation>gradient de curbură (centrele intervalelor)</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>cadre</translation>
    </message>
    <message>
        <source>Press Compute</source>
        <translation>Apăsați „Calculează”</translation>
    </message>
    <message>
        <source>Curvature gradient, %1 frames</source>
        <translation>Gradient de curbură, %1 cadre</translation>
    </message>
    <message>
        <source>%1 frames left out (no plane or no ground truth)</source>
        <translation>%1 cadre omise (fără plan sau fără adevăr de referință)</translation>
    </message>
    <message>
        <source>corrected by %1</source>
        <translation>corectat de %1</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::MainWindow</name>
    <message>
        <source>Depth topic</source>
        <translation>Topic de adâncime</translation>
    </message>
    <message>
        <source>%1 holds several depth topics. Which one is reviewed? (The choice is kept in the review project.)</source>
        <translation>%1 conține mai multe topicuri de adâncime. Care este revizuit? (Alegerea se păstrează în proiectul de revizuire.)</translation>
    </message>
    <message>
        <source>%1 — %2, %3x%4, frames: %5</source>
        <translation>%1 — %2, %3x%4, cadre: %5</translation>
    </message>
    <message>
        <source>; kept in the review project</source>
        <translation>; păstrată în proiectul de revizuire</translation>
    </message>
    <message>
        <source>Estimating the recording&apos;s floor axis from up to 24 of its frames…</source>
        <translation>Se estimează axa podelei înregistrării din cel mult 24 de cadre ale ei…</translation>
    </message>
    <message>
        <source>The recording&apos;s floor axis was not estimated: %1</source>
        <translation>Axa podelei înregistrării nu a fost estimată: %1</translation>
    </message>
    <message>
        <source>The recording&apos;s floor axis was not saved: %1</source>
        <translation>Axa podelei înregistrării nu a fost salvată: %1</translation>
    </message>
    <message>
        <source>The recording&apos;s floor axis: pitch %1°, roll %2° from %3 of %4 sampled frames, %5 disagreeing by more than %6°%7</source>
        <translation>Axa podelei înregistrării: înclinare %1°, ruliu %2° din %3 din %4 cadre eșantionate, %5 diferă cu mai mult de %6°%7</translation>
    </message>
    <message>
        <source>tofmpi studio</source>
        <translation>tofmpi studio</translation>
    </message>
    <message>
        <source>Hide this notice</source>
        <translation>Ascunde acest mesaj</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Cadre</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>Adevăr de referință</translation>
    </message>
    <message>
        <source>3D pick %1</source>
        <translation>Selecție 3D %1</translation>
    </message>
    <message>
        <source>3D %1 ms</source>
        <translation>3D %1 ms</translation>
    </message>
    <message>
        <source>Set the parameters of frame %1</source>
        <translation>Setează parametrii cadrului %1</translation>
    </message>
    <message>
        <source>Model run cancelled</source>
        <translation>Rularea modelului a fost anulată</translation>
    </message>
    <message>
        <source>3D pick (corrected) %1</source>
        <translation>Selecție 3D (corectat) %1</translation>
    </message>
    <message>
        <source>Previous frame (Left)</source>
        <translation>Cadrul anterior (Stânga)</translation>
    </message>
    <message>
        <source>Next frame (Right)</source>
        <translation>Cadrul următor (Dreapta)</translation>
    </message>
    <message>
        <source>Frame index (0-based)</source>
        <translation>Indexul cadrului (de la 0)</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Cadru</translation>
    </message>
    <message>
        <source>%1: the recording has no frames</source>
        <translation>%1: înregistrarea nu conține cadre</translation>
    </message>
    <message>
        <source>%1: unexpected error: %2</source>
        <translation>%1: eroare neașteptată: %2</translation>
    </message>
    <message>
        <source>Cannot open recording</source>
        <translation>Înregistrarea nu poate fi deschisă</translation>
    </message>
    <message>
        <source>%1 — tofmpi studio</source>
        <translation>%1 — tofmpi studio</translation>
    </message>
    <message>
        <source>Review project: %1</source>
        <translation>Proiect de verificare: %1</translation>
    </message>
    <message>
        <source>%1
The review project was not opened and is left untouched; decisions are disabled. Move or repair the file, or open the recording with --project FILE.</source>
        <translation>%1
Proiectul de verificare nu a fost deschis și a rămas neatins; deciziile sunt dezactivate. Mutați sau reparați fișierul ori deschideți înregistrarea cu --project FIȘIER.</translation>
    </message>
    <message>
        <source>Cannot save the camera</source>
        <translation>Parametrii camerei nu pot fi salvați</translation>
    </message>
    <message>
        <source>No pending frame left</source>
        <translation>Nu mai există cadre în așteptare</translation>
    </message>
    <message>
        <source>of %1</source>
        <translation>din %1</translation>
    </message>
    <message>
        <source>no review</source>
        <translation>fără verificare</translation>
    </message>
    <message>
        <source>No recording (File &gt; Open recording...)</source>
        <translation>Nicio înregistrare (Fișier &gt; Deschide înregistrarea...)</translation>
    </message>
    <message>
        <source>%1 [%2, %3×%4]</source>
        <translation>%1 [%2, %3×%4]</translation>
    </message>
    <message>
        <source>
review: %1</source>
        <translation>
proiect de verificare: %1</translation>
    </message>
    <message>
        <source>frame %1 of %2</source>
        <translation>cadrul %1 din %2</translation>
    </message>
    <message>
        <source>intrinsics: %1, fx %2 fy %3 cx %4 cy %5, %6 depth</source>
        <translation>parametri intrinseci: %1, fx %2 fy %3 cx %4 cy %5, adâncime: %6</translation>
    </message>
    <message>
        <source> (+%1 more)</source>
        <translation> (+%1 în plus)</translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>Deschide înregistrarea</translation>
    </message>
    <message>
        <source>Recordings (%1);;All files (*)</source>
        <translation>Înregistrări (%1);;Toate fișierele (*)</translation>
    </message>
    <message>
        <source>Recording info — %1</source>
        <translation>Informații despre înregistrare — %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fișier</translation>
    </message>
    <message>
        <source>&amp;Open recording...</source>
        <translation>&amp;Deschide înregistrarea...</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Deschide &amp;recente</translation>
    </message>
    <message>
        <source>Recording &amp;info</source>
        <translation>I&amp;nformații despre înregistrare</translation>
    </message>
    <message>
        <source>&amp;Camera intrinsics...</source>
        <translation>Parametri intrinseci ai &amp;camerei...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Ieșire</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editare</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Anulează</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Refă</translation>
    </message>
    <message>
        <source>&amp;Review</source>
        <translation>&amp;Verificare</translation>
    </message>
    <message>
        <source>&amp;Accept frame</source>
        <translation>&amp;Acceptă cadrul</translation>
    </message>
    <message>
        <source>&amp;Reject frame</source>
        <translation>&amp;Respinge cadrul</translation>
    </message>
    <message>
        <source>&amp;Flag frame...</source>
        <translation>&amp;Marchează cadrul...</translation>
    </message>
    <message>
        <source>Edit &amp;note...</source>
        <translation>Editează &amp;nota...</translation>
    </message>
    <message>
        <source>&amp;Copy parameters from previous frame</source>
        <translation>&amp;Copiază parametrii de la cadrul anterior</translation>
    </message>
    <message>
        <source>Apply parameters to &amp;following pending frames</source>
        <translation>Aplică parametrii cadrelor &amp;următoare în așteptare</translation>
    </message>
    <message>
        <source>Use the &amp;default parameters</source>
        <translation>Folosește parametrii &amp;impliciți</translation>
    </message>
    <message>
        <source>&amp;Make these parameters the project&apos;s defaults</source>
        <translation>&amp;Setează acești parametri ca impliciți ai proiectului</translation>
    </message>
    <message>
        <source>Ad&amp;vance after decision</source>
        <translation>A&amp;vansează după decizie</translation>
    </message>
    <message>
        <source>F&amp;rame</source>
        <translation>&amp;Cadru</translation>
    </message>
    <message>
        <source>&amp;Previous</source>
        <translation>&amp;Anterior</translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation>&amp;Următor</translation>
    </message>
    <message>
        <source>Next p&amp;ending</source>
        <translation>Următorul în aș&amp;teptare</translation>
    </message>
    <message>
        <source>&amp;First</source>
        <translation>&amp;Primul</translation>
    </message>
    <message>
        <source>&amp;Last</source>
        <translation>U&amp;ltimul</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Vizualizare</translation>
    </message>
    <message>
        <source>&amp;Toggle raw / ground truth (single view)</source>
        <translation>&amp;Comută brut / adevăr de referință (vedere unică)</translation>
    </message>
    <message>
        <source>Side by &amp;side</source>
        <translation>&amp;Alăturat</translation>
    </message>
    <message>
        <source>&amp;Difference image</source>
        <translation>Imagine de &amp;diferență</translation>
    </message>
    <message>
        <source>Overlay &amp;loose inliers</source>
        <translation>Suprapune inlierii &amp;largi</translation>
    </message>
    <message>
        <source>Overlay t&amp;ight inliers</source>
        <translation>Suprapune inlierii &amp;stricți</translation>
    </message>
    <message>
        <source>Overlay &amp;changed pixels</source>
        <translation>Suprapune pi&amp;xelii modificați</translation>
    </message>
    <message>
        <source>3D: cycle raw / &amp;ground truth / both</source>
        <translation>3D: alternează brut / adevăr de &amp;referință / ambele</translation>
    </message>
    <message>
        <source>3D: colour by inlier c&amp;lass</source>
        <translation>3D: colorare după clasa &amp;inlierilor</translation>
    </message>
    <message>
        <source>&amp;Reset 3D view</source>
        <translation>Resetează v&amp;ederea 3D</translation>
    </message>
    <message>
        <source>Reset 2D &amp;zoom</source>
        <translation>Resetează &amp;zoomul 2D</translation>
    </message>
    <message>
        <source>&amp;Model</source>
        <translation>&amp;Model</translation>
    </message>
    <message>
        <source>&amp;Load model...</source>
        <translation>Î&amp;ncarcă modelul...</translation>
    </message>
    <message>
        <source>&amp;Run on this frame</source>
        <translation>&amp;Rulează pe acest cadru</translation>
    </message>
    <message>
        <source>Run on every frame &amp;shown</source>
        <translation>Rulează pe fiecare cadru &amp;afișat</translation>
    </message>
    <message>
        <source>Curvature-gradient &amp;histograms...</source>
        <translation>&amp;Histograme ale gradientului de curbură...</translation>
    </message>
    <message>
        <source>&amp;Cancel the run</source>
        <translation>Anu&amp;lează rularea</translation>
    </message>
    <message>
        <source>2D: corrected depth as a &amp;third view</source>
        <translation>2D: adâncimea corectată ca a &amp;treia vedere</translation>
    </message>
    <message>
        <source>3D: corrected cloud &amp;beside (linked cameras)</source>
        <translation>3D: nor &amp;corectat alături (camere legate)</translation>
    </message>
    <message>
        <source>Show the &amp;corrected depth</source>
        <translation>A&amp;fișează adâncimea corectată</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Ajutor</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>Comenzi rapide de la &amp;tastatură</translation>
    </message>
    <message>
        <source>&amp;Getting started</source>
        <translation>&amp;Primii pași</translation>
    </message>
    <message>
        <source>&amp;About tofmpi studio</source>
        <translation>&amp;Despre tofmpi studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Keyboard&lt;/h3&gt;&lt;table cellspacing=&apos;4&apos;&gt;</source>
        <translation>&lt;h3&gt;Tastatură&lt;/h3&gt;&lt;table cellspacing=&apos;4&apos;&gt;</translation>
    </message>
    <message>
        <source>&lt;/table&gt;&lt;h3&gt;Mouse&lt;/h3&gt;&lt;table cellspacing=&apos;4&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D wheel&lt;/b&gt;&lt;/td&gt;&lt;td&gt;zoom around the cursor (both views)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;pan when zoomed; double click resets&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D hover&lt;/b&gt;&lt;/td&gt;&lt;td&gt;value readout; the pixel is marked in 3D&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;3D left drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;rotate; Shift or middle drag pans; wheel zooms&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;3D click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;pick a point; it is marked in 2D&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;/table&gt;&lt;h3&gt;Mouse&lt;/h3&gt;&lt;table cellspacing=&apos;4&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D: rotiță&lt;/b&gt;&lt;/td&gt;&lt;td&gt;zoom în jurul cursorului (ambele vederi)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D: tragere&lt;/b&gt;&lt;/td&gt;&lt;td&gt;deplasare când imaginea este mărită; dublu clic resetează&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;2D: survolare&lt;/b&gt;&lt;/td&gt;&lt;td&gt;afișarea valorii; pixelul este marcat în 3D&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;3D: tragere cu butonul stâng&lt;/b&gt;&lt;/td&gt;&lt;td&gt;rotire; Shift sau tragerea cu butonul din mijloc deplasează; rotița face zoom&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;3D: clic&lt;/b&gt;&lt;/td&gt;&lt;td&gt;selectează un punct; acesta este marcat în 2D&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <source>Keyboard shortcuts — tofmpi studio</source>
        <translation>Comenzi rapide de la tastatură — tofmpi studio</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(niciuna)</translation>
    </message>
    <message>
        <source>Clear the list</source>
        <translation>Golește lista</translation>
    </message>
    <message>
        <source>Frame %1: no 3D view: %2</source>
        <translation>Cadrul %1: nicio vedere 3D: %2</translation>
    </message>
    <message>
        <source>Frame %1: no ground-truth cloud: %2</source>
        <translation>Cadrul %1: niciun nor de referință: %2</translation>
    </message>
    <message>
        <source>Frame %1: %2</source>
        <translation>Cadrul %1: %2</translation>
    </message>
    <message>
        <source>Model not loaded: %1</source>
        <translation>Modelul nu a fost încărcat: %1</translation>
    </message>
    <message>
        <source>Model %1 loaded (%2)</source>
        <translation>Modelul %1 a fost încărcat (%2)</translation>
    </message>
    <message>
        <source>Load correction model</source>
        <translation>Încarcă modelul de corecție</translation>
    </message>
    <message>
        <source>Models (*.model *.tofmpi *.pt *.pth *.ckpt);;All files (*)</source>
        <translation>Modele (*.model *.tofmpi *.pt *.pth *.ckpt);;Toate fișierele (*)</translation>
    </message>
    <message>
        <source>Running the model on frame %1...</source>
        <translation>Se rulează modelul pe cadrul %1...</translation>
    </message>
    <message>
        <source>Model: %1</source>
        <translation>Model: %1</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Frame %1 corrected by %2 in %3</source>
        <translation>Cadrul %1 a fost corectat de %2 în %3</translation>
    </message>
    <message>
        <source>Flag frame %1</source>
        <translation>Marchează cadrul %1</translation>
    </message>
    <message>
        <source>Note (optional):</source>
        <translation>Notă (opțional):</translation>
    </message>
    <message>
        <source>Note of frame %1</source>
        <translation>Nota cadrului %1</translation>
    </message>
    <message>
        <source>Note:</source>
        <translation>Notă:</translation>
    </message>
    <message>
        <source>Frame %1 is not in the review project (%2 frames)</source>
        <translation>Cadrul %1 nu face parte din proiectul de verificare (%2 cadre)</translation>
    </message>
    <message>
        <source>The decision was not saved: %1</source>
        <translation>Decizia nu a fost salvată: %1</translation>
    </message>
    <message>
        <source>Frame %1: %2 (saved)</source>
        <translation>Cadrul %1: %2 (salvat)</translation>
    </message>
    <message>
        <source>Parameters not applied: %1</source>
        <translation>Parametrii nu au fost aplicați: %1</translation>
    </message>
    <message>
        <source>The parameters were not saved: %1</source>
        <translation>Parametrii nu au fost salvați: %1</translation>
    </message>
    <message>
        <source>Copy the parameters of frame %1 to frame %2</source>
        <translation>Copiază parametrii cadrului %1 în cadrul %2</translation>
    </message>
    <message>
        <source>Apply the parameters of frame %1 to %2 following frames</source>
        <translation>Aplică parametrii cadrului %1 la %2 cadre următoare</translation>
    </message>
    <message>
        <source>Parameters applied to %1 following pending frames; %2 decided frames kept</source>
        <translation>Parametrii au fost aplicați la %1 cadre următoare în așteptare; %2 cadre deja decise au rămas neschimbate</translation>
    </message>
    <message>
        <source>Use the default parameters for frame %1</source>
        <translation>Folosește parametrii impliciți pentru cadrul %1</translation>
    </message>
    <message>
        <source>Change the project&apos;s defaults</source>
        <translation>Modifică valorile implicite ale proiectului</translation>
    </message>
    <message>
        <source>The defaults were not saved: %1</source>
        <translation>Valorile implicite nu au fost salvate: %1</translation>
    </message>
    <message>
        <source>Project defaults changed (saved)</source>
        <translation>Valorile implicite ale proiectului au fost modificate (salvate)</translation>
    </message>
    <message>
        <source>The review position was not saved: %1</source>
        <translation>Poziția de verificare nu a fost salvată: %1</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Ieșire</translation>
    </message>
    <message>
        <source>A model is training (Model &gt; Train on accepted frames...). Quit anyway? The run is cancelled; its weights so far stay in its checkpoint.</source>
        <translation>Un model se antrenează (Model &gt; Antrenare pe cadrele acceptate...). Ieșiți totuși? Rularea este anulată; ponderile de până acum rămân în punctul său de control.</translation>
    </message>
    <message>
        <source>&amp;Train on accepted frames...</source>
        <translation>&amp;Antrenare pe cadrele acceptate...</translation>
    </message>
    <message>
        <source>&amp;Fast inference (bf16)</source>
        <translation>Inferență &amp;rapidă (bf16)</translation>
    </message>
    <message>
        <source>Runs the network in bfloat16: about twice as fast, the correction within about 0.1 mm of float&apos;s (residual-head models)</source>
        <translation>Rulează rețeaua în bfloat16: de circa două ori mai repede, corecția la circa 0,1 mm de cea în float (modele cu cap rezidual)</translation>
    </message>
    <message>
        <source>This CPU has no native bfloat16 (avx512_bf16): the models run in float</source>
        <translation>Acest procesor nu calculează nativ bfloat16 (avx512_bf16): modelele rulează în float</translation>
    </message>
    <message>
        <source>Models run in bfloat16</source>
        <translation>Modelele rulează în bfloat16</translation>
    </message>
    <message>
        <source>Models run in float</source>
        <translation>Modelele rulează în float</translation>
    </message>
    <message>
        <source>3D pick (model B) %1</source>
        <translation>Selecție 3D (modelul B) %1</translation>
    </message>
    <message>
        <source>C&amp;ompare with another model...</source>
        <translation>C&amp;ompară cu alt model...</translation>
    </message>
    <message>
        <source>Comparing %1 (A) with %2 (B)</source>
        <translation>Se compară %1 (A) cu %2 (B)</translation>
    </message>
    <message>
        <source>Load a second model to compare with (Model &gt; Load model): the active one is A, the other B</source>
        <translation>Încărcați un al doilea model pentru comparație (Model &gt; Încarcă modelul): cel activ este A, celălalt B</translation>
    </message>
    <message>
        <source>Compare with</source>
        <translation>Compară cu</translation>
    </message>
    <message>
        <source>Model B (A is the active model, %1):</source>
        <translation>Modelul B (A este modelul activ, %1):</translation>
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
        <translation>Calitatea a %1 cadre calculată în %2 s (%3 fără referință)</translation>
    </message>
    <message>
        <source>The decisions were not saved: %1</source>
        <translation>Deciziile nu au fost salvate: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s): %1 (saved)</source>
        <translation>
            <numerusform>%n cadru: %1 (salvat)</numerusform>
            <numerusform>%n cadre: %1 (salvate)</numerusform>
            <numerusform>%n de cadre: %1 (salvate)</numerusform>
        </translation>
    </message>
    <message>
        <source>Rule not applied: %1</source>
        <translation>Regula nu a fost aplicată: %1</translation>
    </message>
    <message>
        <source>No pending frame matches %1.</source>
        <translation>Niciun cadru în așteptare nu respectă %1.</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Acceptă</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>Respinge</translation>
    </message>
    <message>
        <source>Flag</source>
        <translation>Marchează</translation>
    </message>
    <message>
        <source>Apply to pending frames</source>
        <translation>Aplică cadrelor în așteptare</translation>
    </message>
    <message numerus="yes">
        <source>%1 %n pending frame(s) matching
%2
?</source>
        <translation>
            <numerusform>%1 %n cadru în așteptare care respectă
%2
?</numerusform>
            <numerusform>%1 %n cadre în așteptare care respectă
%2
?</numerusform>
            <numerusform>%1 %n de cadre în așteptare care respectă
%2
?</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 %n pending frame(s) by rule</source>
        <translation>
            <numerusform>%1 %n cadru în așteptare după regulă</numerusform>
            <numerusform>%1 %n cadre în așteptare după regulă</numerusform>
            <numerusform>%1 %n de cadre în așteptare după regulă</numerusform>
        </translation>
    </message>
    <message>
        <source>Recording overview</source>
        <translation>Prezentarea înregistrării</translation>
    </message>
    <message>
        <source>&amp;Fit the 2D and 3D views to the image</source>
        <translation>&amp;Potrivește vederile 2D și 3D la imagine</translation>
    </message>
    <message>
        <source>Share the width between the 2D images and the 3D view by the image&apos;s aspect; moving the divider by hand turns it off</source>
        <translation>Împarte lățimea între imaginile 2D și vederea 3D după proporțiile imaginii; mutarea manuală a separatorului o dezactivează</translation>
    </message>
    <message>
        <source>Model measured on %1 frames in %2 s (%3 without a result)</source>
        <translation>Model măsurat pe %1 cadre în %2 s (%3 fără rezultat)</translation>
    </message>
    <message>
        <source>The model was not measured: %1</source>
        <translation>Modelul nu a fost măsurat: %1</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::ModelBar</name>
    <message>
        <source>Model</source>
        <translation>Model</translation>
    </message>
    <message>
        <source> Model </source>
        <translation> Model </translation>
    </message>
    <message>
        <source>The active correction model (the 2D corrected views, the corrected cloud and the histograms use it); results are kept per frame and model</source>
        <translation>Modelul de corecție activ (îl folosesc vederile 2D corectate, norul de puncte corectat și histogramele); rezultatele sunt păstrate pentru fiecare cadru și model</translation>
    </message>
    <message>
        <source>Load...</source>
        <translation>Încarcă...</translation>
    </message>
    <message>
        <source>Load another model: a tofmpi model, a training checkpoint or TorchScript (Ctrl+M)</source>
        <translation>Încarcă alt model: un model tofmpi, un checkpoint de antrenare sau TorchScript (Ctrl+M)</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Elimină</translation>
    </message>
    <message>
        <source>Unload the active model</source>
        <translation>Închide modelul activ</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Rulează</translation>
    </message>
    <message>
        <source>Run the active model on this frame (M)</source>
        <translation>Rulează modelul activ pe acest cadru (M)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Anulează</translation>
    </message>
    <message>
        <source>Cancel the run in progress (its result is dropped)</source>
        <translation>Anulează rularea în curs (rezultatul ei este abandonat)</translation>
    </message>
    <message>
        <source>(no model: Load...)</source>
        <translation>(niciun model: Încarcă...)</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::ModelRunner</name>
    <message>
        <source>%1 runs in float: %2</source>
        <translation>%1 rulează în float: %2</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::OverviewChart</name>
    <message>
        <source>Floor RMS raw (mm)</source>
        <translation>RMS podea brut (mm)</translation>
    </message>
    <message>
        <source>Floor RMS ground truth (mm)</source>
        <translation>RMS podea referință (mm)</translation>
    </message>
    <message>
        <source>Tight inliers (%)</source>
        <translation>Inlieri strânși (%)</translation>
    </message>
    <message>
        <source>Fill rate (%)</source>
        <translation>Rată de umplere (%)</translation>
    </message>
    <message>
        <source>Loose vs tight normal (°)</source>
        <translation>Normala largă vs. strânsă (°)</translation>
    </message>
    <message>
        <source>Floor axis pitch (°)</source>
        <translation>Înclinarea axei podelei (°)</translation>
    </message>
    <message>
        <source>Floor axis roll (°)</source>
        <translation>Ruliul axei podelei (°)</translation>
    </message>
    <message>
        <source>Multipath estimate (mm)</source>
        <translation>Estimare multipath (mm)</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avertismente</translation>
    </message>
    <message>
        <source>The quality drawn over the frame index; click a point to go to its frame, drag along the frames to list a range in the frame table</source>
        <translation>Calitatea desenată pe indicele cadrului; clic pe un punct merge la cadrul lui, tragerea de-a lungul cadrelor listează un interval în tabelul de cadre</translation>
    </message>
    <message>
        <source>All frames</source>
        <translation>Toate cadrele</translation>
    </message>
    <message>
        <source>List every frame again</source>
        <translation>Listează din nou toate cadrele</translation>
    </message>
    <message>
        <source>shown</source>
        <translation>afișat</translation>
    </message>
    <message>
        <source>frames %1–%2 listed</source>
        <translation>cadrele %1–%2 listate</translation>
    </message>
    <message>
        <source>Model error on the floor (mm)</source>
        <translation>Eroarea modelului pe podea (mm)</translation>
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
        <translation>%1: înclinare %2°, ruliu %3°</translation>
    </message>
    <message>
        <source>Auto (from the frame)</source>
        <translation>Automat (din cadru)</translation>
    </message>
    <message>
        <source>Camera above the floor</source>
        <translation>Camera deasupra podelei</translation>
    </message>
    <message>
        <source>Camera pitch and roll</source>
        <translation>Înclinarea și ruliul camerei</translation>
    </message>
    <message>
        <source>Camera pitch, down positive: editing it sets the floor axis yourself</source>
        <translation>Înclinarea camerei, pozitivă în jos: modificând-o stabiliți singur axa podelei</translation>
    </message>
    <message>
        <source>Camera roll, right side up positive: editing it sets the floor axis yourself</source>
        <translation>Ruliul camerei, pozitiv cu partea dreaptă în sus: modificându-l stabiliți singur axa podelei</translation>
    </message>
    <message>
        <source>Camera −Y (reference code)</source>
        <translation>Camera −Y (codul de referință)</translation>
    </message>
    <message>
        <source>Floor axis</source>
        <translation>Axa podelei</translation>
    </message>
    <message>
        <source>The recording&apos;s</source>
        <translation>A înregistrării</translation>
    </message>
    <message>
        <source>Where the floor&apos;s normal comes from: estimated in each frame, the camera&apos;s pitch and roll as you set them, the camera&apos;s −Y, or the recording&apos;s (one consensus of its frames, estimated once and kept in the review project)</source>
        <translation>De unde vine normala podelei: estimată în fiecare cadru, din înclinarea și ruliul camerei așa cum le setați, axa −Y a camerei sau cea a înregistrării (un consens al cadrelor ei, estimat o dată și păstrat în proiectul de revizuire)</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>ruliu</translation>
    </message>
    <message>
        <source>Ground-truth parameters</source>
        <translation>Parametrii adevărului de referință</translation>
    </message>
    <message>
        <source>custom</source>
        <translation>personalizat</translation>
    </message>
    <message>
        <source>paper: the paper&apos;s numbers (cm) with the robust engine; reference: what the public reference code runs. The camera pitch is kept.</source>
        <translation>paper: valorile din articol (cm), cu motorul robust; reference: ceea ce rulează codul public de referință. Înclinarea camerei se păstrează.</translation>
    </message>
    <message>
        <source>robust: MPI-aware refinement; plain: the method as the paper writes it; reference: PCL, as the reference code</source>
        <translation>robust: rafinare care ține cont de MPI; plain: metoda așa cum este descrisă în articol; reference: PCL, ca în codul de referință</translation>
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
        <translation>Etapa 1: punctele aflate la cel mult această distanță de planul larg</translation>
    </message>
    <message>
        <source>Stage 2: points within this distance of the tight plane</source>
        <translation>Etapa 2: punctele aflate la cel mult această distanță de planul strict</translation>
    </message>
    <message>
        <source>Stage 1: the plane normal within this angle of the floor axis</source>
        <translation>Etapa 1: normala planului se află în limita acestui unghi față de axa podelei</translation>
    </message>
    <message>
        <source>Stage 2: the plane normal within this angle of the floor axis</source>
        <translation>Etapa 2: normala planului se află în limita acestui unghi față de axa podelei</translation>
    </message>
    <message>
        <source>RANSAC hypotheses per stage at most (it stops earlier once the success probability is reached)</source>
        <translation>Numărul maxim de ipoteze RANSAC pe etapă (se oprește mai devreme când este atinsă probabilitatea de succes)</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Presetare</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mod</translation>
    </message>
    <message>
        <source>Loose threshold</source>
        <translation>Prag larg</translation>
    </message>
    <message>
        <source>Loose angle</source>
        <translation>Unghi larg</translation>
    </message>
    <message>
        <source>Tight threshold</source>
        <translation>Prag strict</translation>
    </message>
    <message>
        <source>Tight angle</source>
        <translation>Unghi strict</translation>
    </message>
    <message>
        <source>Camera pitch</source>
        <translation>Înclinarea camerei</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Iterații</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Nou</translation>
    </message>
    <message>
        <source>Draw a new random seed (the result depends on it; it is saved with the frame)</source>
        <translation>Generează o nouă sămânță aleatoare (rezultatul depinde de ea; se salvează împreună cu cadrul)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Sămânță</translation>
    </message>
    <message>
        <source>Copy from previous</source>
        <translation>Copiază de la anterior</translation>
    </message>
    <message>
        <source>Use the parameters of the previous frame (P)</source>
        <translation>Folosește parametrii cadrului anterior (P)</translation>
    </message>
    <message>
        <source>Apply to following</source>
        <translation>Aplică următoarelor</translation>
    </message>
    <message>
        <source>Give the following frames these parameters</source>
        <translation>Atribuie acești parametri cadrelor următoare</translation>
    </message>
    <message>
        <source>Use defaults</source>
        <translation>Valori implicite</translation>
    </message>
    <message>
        <source>Forget this frame&apos;s own parameters</source>
        <translation>Renunță la parametrii proprii ai acestui cadru</translation>
    </message>
    <message>
        <source>Make defaults</source>
        <translation>Setează ca implicite</translation>
    </message>
    <message>
        <source>Make these the project&apos;s defaults, used by every frame without its own parameters</source>
        <translation>Setează acești parametri ca valori implicite ale proiectului, folosite de fiecare cadru fără parametri proprii</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Rezultat</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>inactiv</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>se calculează…</translation>
    </message>
    <message>
        <source>This frame has its own parameters.</source>
        <translation>Acest cadru are parametri proprii.</translation>
    </message>
    <message>
        <source>This frame uses the project&apos;s defaults.</source>
        <translation>Acest cadru folosește valorile implicite ale proiectului.</translation>
    </message>
    <message>
        <source>No ground truth: %1</source>
        <translation>Niciun adevăr de referință: %1</translation>
    </message>
    <message>
        <source>Loose inliers</source>
        <translation>Inlieri largi</translation>
    </message>
    <message>
        <source>Tight inliers</source>
        <translation>Inlieri stricți</translation>
    </message>
    <message>
        <source>Floor pixels</source>
        <translation>Pixeli de podea</translation>
    </message>
    <message>
        <source>Changed pixels</source>
        <translation>Pixeli modificați</translation>
    </message>
    <message>
        <source>Floor RMS raw</source>
        <translation>RMS podea brut</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Floor RMS ground truth</source>
        <translation>RMS podea adevăr de referință</translation>
    </message>
    <message>
        <source>Fill rate</source>
        <translation>Rată de umplere</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Loose vs tight normal</source>
        <translation>Normala largă vs. strictă</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Engine</source>
        <translation>Motor</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Request to view</source>
        <translation>De la cerere la afișare</translation>
    </message>
    <message>
        <source>No result yet.</source>
        <translation>Încă niciun rezultat.</translation>
    </message>
    <message>
        <source>up to date</source>
        <translation>actualizat</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::TrainDialog</name>
    <message>
        <source>Train on accepted frames</source>
        <translation>Antrenare pe cadrele acceptate</translation>
    </message>
    <message>
        <source>Quick: a useful model in about 10 minutes on 2 cores</source>
        <translation>Rapid: un model util în circa 10 minute pe 2 nuclee</translation>
    </message>
    <message>
        <source>Custom: train&apos;s defaults with the epochs below</source>
        <translation>Personalizat: valorile implicite ale train cu epocile de mai jos</translation>
    </message>
    <message>
        <source>Quick stands for --preset quick: residual head, 320x256 random crops, lr 1e-4 then 1e-5 after epoch 60, 90 epochs, gradients clipped at 1</source>
        <translation>Rapid înseamnă --preset quick: cap rezidual, decupaje aleatoare 320x256, lr 1e-4 apoi 1e-5 după epoca 60, 90 de epoci, gradienți limitați la 1</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Presetare</translation>
    </message>
    <message>
        <source>Epochs</source>
        <translation>Epoci</translation>
    </message>
    <message>
        <source>none</source>
        <translation>niciuna</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Training ends after the epoch past which the next would not fit in this time</source>
        <translation>Antrenarea se încheie după epoca după care următoarea nu ar mai încăpea în acest timp</translation>
    </message>
    <message>
        <source>Time limit</source>
        <translation>Limită de timp</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>Adâncime</translation>
    </message>
    <message>
        <source>Depth and active brightness (AB)</source>
        <translation>Adâncime și luminozitate activă (AB)</translation>
    </message>
    <message>
        <source>What the model sees; multipath depends on the albedo, which the AB image shows</source>
        <translation>Ce vede modelul; interferența multi-cale depinde de albedo, pe care imaginea AB îl arată</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Intrare</translation>
    </message>
    <message>
        <source>Synthetic rooms rendered through this recording&apos;s camera, added to the training frames (their exact geometry is the target)</source>
        <translation>Camere sintetice randate prin camera acestei înregistrări, adăugate la cadrele de antrenare (ținta este geometria lor exactă)</translation>
    </message>
    <message>
        <source>physical multipath</source>
        <translation>multi-cale fizică</translation>
    </message>
    <message>
        <source>heuristic multipath</source>
        <translation>multi-cale euristică</translation>
    </message>
    <message>
        <source>Synthetic frames</source>
        <translation>Cadre sintetice</translation>
    </message>
    <message>
        <source>CPU threads</source>
        <translation>Fire de execuție CPU</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Răsfoire...</translation>
    </message>
    <message>
        <source>Model file</source>
        <translation>Fișier model</translation>
    </message>
    <message>
        <source>The same run from a shell (after tofmpi export-dataset PROJECT --out MODEL.dataset)</source>
        <translation>Aceeași rulare dintr-un shell (după tofmpi export-dataset PROJECT --out MODEL.dataset)</translation>
    </message>
    <message>
        <source>Not started.</source>
        <translation>Nepornit.</translation>
    </message>
    <message>
        <source>Loss per epoch</source>
        <translation>Pierdere pe epocă</translation>
    </message>
    <message>
        <source>training</source>
        <translation>antrenare</translation>
    </message>
    <message>
        <source>validation (held-out accepted frames)</source>
        <translation>validare (cadre acceptate păstrate deoparte)</translation>
    </message>
    <message>
        <source>epoch</source>
        <translation>epocă</translation>
    </message>
    <message>
        <source>loss</source>
        <translation>pierdere</translation>
    </message>
    <message>
        <source>&amp;Train</source>
        <translation>&amp;Antrenare</translation>
    </message>
    <message>
        <source>&amp;Stop and keep</source>
        <translation>&amp;Oprire și păstrare</translation>
    </message>
    <message>
        <source>End after the current epoch and write the model as it is then</source>
        <translation>Încheie după epoca curentă și scrie modelul așa cum este atunci</translation>
    </message>
    <message>
        <source>&amp;Cancel run</source>
        <translation>&amp;Anulare rulare</translation>
    </message>
    <message>
        <source>Abandon the run: no model is written (the weights so far stay in MODEL.ckpt)</source>
        <translation>Abandonează rularea: nu se scrie niciun model (ponderile de până acum rămân în MODEL.ckpt)</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Închidere</translation>
    </message>
    <message>
        <source>Stopping after this epoch...</source>
        <translation>Oprire după această epocă...</translation>
    </message>
    <message>
        <source>Cancelling...</source>
        <translation>Se anulează...</translation>
    </message>
    <message>
        <source>Models (*.model);;All files (*)</source>
        <translation>Modele (*.model);;Toate fișierele (*)</translation>
    </message>
    <message>
        <source>Done: %1 written after %2 epochs, and loaded into the model list.</source>
        <translation>Gata: %1 scris după %2 epoci și încărcat în lista de modele.</translation>
    </message>
    <message>
        <source>This recording has no review project (it could not be opened), so there are no accepted frames to train on.</source>
        <translation>Această înregistrare nu are proiect de revizuire (nu a putut fi deschis), deci nu există cadre acceptate pe care să se antreneze.</translation>
    </message>
    <message>
        <source>No frame of this project is accepted yet. Accept the frames whose ground truth is right (A), then train on them here.</source>
        <translation>Niciun cadru al acestui proiect nu este încă acceptat. Acceptați cadrele al căror adevăr de referință este corect (A), apoi antrenați pe ele aici.</translation>
    </message>
    <message>
        <source>Trains a correction model on the accepted frames of this project (%1), with their ground truth as the target; one frame in three is held out for validation. It runs as its own process: go on reviewing meanwhile.</source>
        <translation>Antrenează un model de corecție pe cadrele acceptate ale acestui proiect (%1), cu adevărul lor de referință ca țintă; un cadru din trei este păstrat pentru validare. Rulează ca proces separat: continuați revizuirea între timp.</translation>
    </message>
    <message>
        <source>%1 exists. Replace it?</source>
        <translation>%1 există. Îl înlocuiți?</translation>
    </message>
    <message>
        <source>Exporting the accepted frames to %1...</source>
        <translation>Se exportă cadrele acceptate în %1...</translation>
    </message>
    <message>
        <source>Exporting the accepted frames: %1 of %2</source>
        <translation>Export cadre acceptate: %1 din %2</translation>
    </message>
    <message>
        <source>Reading the training frames: %1 of %2</source>
        <translation>Citire cadre de antrenare: %1 din %2</translation>
    </message>
    <message>
        <source>Epoch %1 of %2, step %3 of %4: loss %5, %6 elapsed, about %7 left</source>
        <translation>Epoca %1 din %2, pasul %3 din %4: pierdere %5, %6 scurs, mai rămân circa %7</translation>
    </message>
</context>
<context>
    <name>tofmpi::gui::TrainJob</name>
    <message>
        <source>A training run is in progress.</source>
        <translation>O rulare de antrenare este în curs.</translation>
    </message>
    <message>
        <source>The review project %1 does not exist (review some frames first).</source>
        <translation>Proiectul de revizuire %1 nu există (revizuiți mai întâi câteva cadre).</translation>
    </message>
    <message>
        <source>No model file was given.</source>
        <translation>Nu a fost dat niciun fișier model.</translation>
    </message>
    <message>
        <source>%1 exists: choose another model name, or remove it.</source>
        <translation>%1 există: alegeți alt nume de model sau ștergeți-l.</translation>
    </message>
    <message>
        <source>Cancelled while exporting the accepted frames: nothing was trained.</source>
        <translation>Anulat în timpul exportului cadrelor acceptate: nu s-a antrenat nimic.</translation>
    </message>
    <message>
        <source>No accepted frame could be exported (%1 failed).</source>
        <translation>Niciun cadru acceptat nu a putut fi exportat (%1 eșuate).</translation>
    </message>
    <message>
        <source>Exporting the accepted frames failed: %1</source>
        <translation>Exportul cadrelor acceptate a eșuat: %1</translation>
    </message>
    <message>
        <source>%1 accepted frames could not be exported and are left out (see %2/manifest.json).
</source>
        <translation>%1 cadre acceptate nu au putut fi exportate și sunt omise (vezi %2/manifest.json).
</translation>
    </message>
    <message>
        <source>%1 could not be started: %2</source>
        <translation>%1 nu a putut fi pornit: %2</translation>
    </message>
    <message>
        <source>Cancelled after %1 epochs: no model was written; the weights so far are in %2.ckpt (tofmpi train --resume goes on from them).</source>
        <translation>Anulat după %1 epoci: nu s-a scris niciun model; ponderile de până acum sunt în %2.ckpt (tofmpi train --resume continuă de la ele).</translation>
    </message>
    <message>
        <source>Cancelled: no model was written.</source>
        <translation>Anulat: nu s-a scris niciun model.</translation>
    </message>
    <message>
        <source>Training crashed: %1</source>
        <translation>Antrenarea s-a prăbușit: %1</translation>
    </message>
    <message>
        <source>Training failed (exit %1): %2</source>
        <translation>Antrenarea a eșuat (ieșire %1): %2</translation>
    </message>
</context>
</TS>
