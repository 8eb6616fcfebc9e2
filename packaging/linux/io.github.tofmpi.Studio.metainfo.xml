<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo of tofmpi Studio (installed to /usr/share/metainfo). -->
<component type="desktop-application">
  <id>io.github.tofmpi.Studio</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>tofmpi Studio</name>
  <name xml:lang="de">tofmpi Studio</name>
  <name xml:lang="ro">tofmpi Studio</name>
  <summary>Make and review ground truth for ToF multipath correction</summary>
  <summary xml:lang="de">Ground Truth für die ToF-Mehrwegekorrektur erstellen und prüfen</summary>
  <summary xml:lang="ro">Creați și verificați adevărul de referință pentru corecția multicale ToF</summary>
  <description>
    <p>
      tofmpi turns raw Time-of-Flight recordings into vetted ground truth for multipath (MPI)
      planar correction, following the method of Pop and Tamas (2022), and shows what a
      correction network does to them.
    </p>
    <p xml:lang="de">
      tofmpi macht aus rohen Time-of-Flight-Aufnahmen geprüfte Ground Truth für die planare
      Mehrwegekorrektur (MPI) nach der Methode von Pop und Tamas (2022) und zeigt, was ein
      Korrekturnetz daraus macht.
    </p>
    <p xml:lang="ro">
      tofmpi transformă înregistrările Time-of-Flight brute în adevăr de referință verificat
      pentru corecția planară multicale (MPI), după metoda lui Pop și Tamas (2022), și arată ce
      face o rețea de corecție cu ele.
    </p>
    <p>Features:</p>
    <p xml:lang="de">Funktionen:</p>
    <p xml:lang="ro">Funcții:</p>
    <ul>
      <li>Opens ADI ToF SDK and aditof recordings, raw planes, PNG folders and PCD files</li>
      <li xml:lang="de">Öffnet ADI-ToF-SDK- und aditof-Aufnahmen, Rohebenen, PNG-Ordner und PCD-Dateien</li>
      <li xml:lang="ro">Deschide înregistrări ADI ToF SDK și aditof, planuri brute, dosare PNG și fișiere PCD</li>
      <li>Depth image and 3D point cloud side by side, with linked selection</li>
      <li xml:lang="de">Tiefenbild und 3D-Punktwolke nebeneinander, mit gekoppelter Auswahl</li>
      <li xml:lang="ro">Imaginea de adâncime și norul de puncte 3D alăturate, cu selecție legată</li>
      <li>Two-stage RANSAC ground-plane fit, tuned live per frame</li>
      <li xml:lang="de">Zweistufige RANSAC-Bodenebene, pro Bild live eingestellt</li>
      <li xml:lang="ro">Planul solului RANSAC în două etape, reglat în timp real pentru fiecare cadru</li>
      <li>Accept, reject or flag each frame; every decision is saved at once</li>
      <li xml:lang="de">Jedes Bild annehmen, ablehnen oder markieren; jede Entscheidung wird sofort gespeichert</li>
      <li xml:lang="ro">Acceptați, respingeți sau marcați fiecare cadru; fiecare decizie este salvată imediat</li>
      <li>Runs FPN correction models and compares raw, ground truth and corrected depth with curvature-gradient histograms</li>
      <li xml:lang="de">Führt FPN-Korrekturmodelle aus und vergleicht Roh-, Ground-Truth- und korrigierte Tiefe mit Krümmungsgradienten-Histogrammen</li>
      <li xml:lang="ro">Rulează modele de corecție FPN și compară adâncimea brută, de referință și corectată cu histograme ale gradientului de curbură</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.tofmpi.Studio.desktop</launchable>
  <provides>
    <binary>tofmpi-studio</binary>
    <binary>tofmpi</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>DataVisualization</category>
  </categories>
  <keywords>
    <keyword>ToF</keyword>
    <keyword>depth</keyword>
    <keyword>point cloud</keyword>
    <keyword>multipath</keyword>
    <keyword>RANSAC</keyword>
  </keywords>
  <developer_name>The tofmpi developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First release: review studio, batch ground truth and datasets, FPN correction model.</p>
      </description>
    </release>
  </releases>
</component>
