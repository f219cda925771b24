<?xml version="1.0" encoding="UTF-8"?>
<!--
  Builds Chapter 14's movies the way a Flash developer built them with MTASC:
  each FLA equivalent becomes a stage SWF (fla2swf, the job swfmill did), then
  the compiler adds the AS2 classes to it:

    mtasc -swf build/stage/ch14_01.swf -out swf/ch14_01.swf -main -version 8
          -cp as2 Ch14_01.as

  The stage SWF carries the size and frame rate (MTASC's -header would make a
  new SWF and drop the stage, so it is not given).

  Targets (ant -p lists them): build (default), test, play, clean; each sets up
  what it needs (the compiler with cargo, the npm packages, Chromium) or says in
  one line what to run. The compiler and the stage builder are taken from
  cargo's own target directory (cargo metadata: CARGO_TARGET_DIR and
  .cargo/config.toml count).
  Use the real MTASC instead of the project's own compiler:
    ant -Dmtasc=/path/to/mtasc
-->
<project name="ch14-inverse-kinematics" default="build" basedir="."
         xmlns:if="ant:if" xmlns:unless="ant:unless">
  <description>Chapter 14 of Making Things Move: the book's AS2 compiled to SWF 8, played in Ruffle.</description>

  <property environment="env"/>
  <property name="swf.dir" location="swf"/>
  <property name="stage.dir" location="build/stage"/>
  <property name="check.dir" location="build/check"/>
  <condition property="port" value="${env.PORT}" else="8014">
    <isset property="env.PORT"/>
  </condition>
  <property name="chromium" location="/usr/bin/chromium"/>
  <property name="cargo.build.args" value="build --release --locked -p as2c -p fla2swf"/>

  <!-- Builds one example: its FLA equivalent into a stage SWF, then its class (and the probe) into that. -->
  <macrodef name="example">
    <attribute name="name"/>
    <attribute name="class"/>
    <attribute name="out" default="${swf.dir}"/>
    <sequential>
      <local name="rc"/>
      <local name="rejected.msg"/>
      <mkdir dir="${stage.dir}"/>
      <local name="stage.rc"/>
      <exec executable="${fla2swf}" failonerror="false" resultproperty="stage.rc">
        <arg file="fla_equivalents/@{name}.toml"/>
        <arg value="-o"/><arg file="${stage.dir}/@{name}.swf"/>
        <arg value="--manifest"/><arg file="${stage.dir}/@{name}.json"/>
      </exec>
      <fail message="@{name}: fla2swf could not build fla_equivalents/@{name}.toml (its messages are above)">
        <condition><not><equals arg1="${stage.rc}" arg2="0"/></not></condition>
      </fail>
      <mkdir dir="@{out}"/>
      <exec executable="${mtasc}" resultproperty="rc" failonerror="false">
        <arg value="-swf"/><arg file="${stage.dir}/@{name}.swf"/>
        <arg value="-out"/><arg file="@{out}/@{name}.swf"/>
        <arg value="-main"/>
        <arg value="-version"/><arg value="8"/>
        <arg value="-cp"/><arg file="as2"/>
        <arg value="@{class}.as"/>
      </exec>
      <fail message="@{name}: ${mtasc} failed (exit ${rc})">
        <condition>
          <and>
            <isset property="own.compiler"/>
            <not><equals arg1="${rc}" arg2="0"/></not>
          </and>
        </condition>
      </fail>
      <condition property="rejected.msg"
                 value="@{name}: ${mtasc} rejected this example (exit ${rc}, its messages above). The real MTASC scopes var per block where Flash 8 scoped it per function, which the book relies on in drag_two_segments_inline, ch14_06, ch14_07 and ch14_08. Going on with the rest.">
        <not><equals arg1="${rc}" arg2="0"/></not>
      </condition>
      <echo message="${rejected.msg}" level="warning" if:set="rejected.msg"/>
      <fail message="swf/@{name}.swf is stale: a fresh build differs from it. Run ./ch14 build and commit swf/.">
        <condition>
          <and>
            <not><equals arg1="@{out}" arg2="${swf.dir}"/></not>
            <not><filesmatch file1="@{out}/@{name}.swf" file2="${swf.dir}/@{name}.swf"/></not>
          </and>
        </condition>
      </fail>
    </sequential>
  </macrodef>

  <!-- Every example of the catalogue (examples.json), in its order: node reads it for Ant as
       "name:Class name:Class ...", and each-example builds the first and then, itself, the rest. -->
  <macrodef name="all-examples">
    <attribute name="out" default="${swf.dir}"/>
    <sequential>
      <local name="catalogue"/>
      <local name="catalogue.rc"/>
      <local name="catalogue.problem"/>
      <local name="node.found"/>
      <available property="node.found" file="node" filepath="${env.PATH}"/>
      <fail message="node (Node.js 20 or newer) is needed to read the examples from examples.json: sudo apt-get install -y nodejs" unless:set="node.found"/>
      <exec executable="node" failonerror="false" outputproperty="catalogue" resultproperty="catalogue.rc"
            errorproperty="catalogue.problem">
        <arg value="-p"/>
        <arg value="require('./examples.json').examples.map((e) => e.name + ':' + e.className).join(' ')"/>
      </exec>
      <fail message="node could not read examples.json: ${catalogue.problem}">
        <condition><not><equals arg1="${catalogue.rc}" arg2="0"/></not></condition>
      </fail>
      <each-example list="${catalogue}" out="@{out}"/>
    </sequential>
  </macrodef>

  <macrodef name="each-example">
    <attribute name="list"/>
    <attribute name="out"/>
    <sequential>
      <local name="first.name"/>
      <local name="first.class"/>
      <local name="rest"/>
      <loadresource property="first.name">
        <string value="@{list}"/>
        <filterchain><replaceregex pattern="^(\w+):.*$" replace="\1"/></filterchain>
      </loadresource>
      <loadresource property="first.class">
        <string value="@{list}"/>
        <filterchain><replaceregex pattern="^\w+:(\w+).*$" replace="\1"/></filterchain>
      </loadresource>
      <loadresource property="rest" quiet="true">
        <string value="@{list}"/>
        <filterchain><replaceregex pattern="^\S+\s*" replace=""/></filterchain>
      </loadresource>
      <example out="@{out}" name="${first.name}" class="${first.class}"/>
      <each-example list="${rest}" out="@{out}" if:set="rest"/>
    </sequential>
  </macrodef>

  <!-- Where cargo puts its builds, as cargo metadata says (it honours CARGO_TARGET_DIR and
       .cargo/config.toml); without cargo, the tools may still be there from an earlier build. -->
  <target name="cargo-target">
    <available property="cargo.found" file="cargo" filepath="${env.PATH}"/>
    <exec executable="cargo" if:set="cargo.found" failonerror="false"
          outputproperty="cargo.metadata" errorproperty="cargo.metadata.errors" resultproperty="cargo.metadata.rc">
      <arg line="metadata --format-version 1 --no-deps"/>
    </exec>
    <fail message="cargo metadata failed: ${cargo.metadata.errors}" if:set="cargo.found">
      <condition><not><equals arg1="${cargo.metadata.rc}" arg2="0"/></not></condition>
    </fail>
    <loadresource property="cargo.target.dir" if:set="cargo.found">
      <propertyresource name="cargo.metadata"/>
      <filterchain>
        <tokenfilter><replaceregex pattern='^.*"target_directory":"([^"]*)".*$' replace="\1"/></tokenfilter>
        <striplinebreaks/>
      </filterchain>
    </loadresource>
    <condition property="cargo.target.dir" value="${env.CARGO_TARGET_DIR}">
      <isset property="env.CARGO_TARGET_DIR"/>
    </condition>
    <property name="cargo.target.dir" location="target"/>
    <property name="as2c" location="${cargo.target.dir}/release/as2c"/>
    <property name="mtasc" location="${as2c}"/>
    <property name="fla2swf" location="${cargo.target.dir}/release/fla2swf"/>
    <condition property="own.compiler">
      <equals arg1="${mtasc}" arg2="${as2c}"/>
    </condition>
  </target>

  <target name="tools" depends="cargo-target"
          description="Builds the compiler (as2c) and the stage builder (fla2swf) with cargo, where cargo puts them">
    <exec executable="cargo" if:set="cargo.found" failonerror="false" resultproperty="cargo.build.rc">
      <arg line="${cargo.build.args}"/>
    </exec>
    <fail message="cargo could not build as2c and fla2swf (its messages are above): cargo ${cargo.build.args}" if:set="cargo.found">
      <condition><not><equals arg1="${cargo.build.rc}" arg2="0"/></not></condition>
    </fail>
    <condition property="cargo.hint" value="" else=" (cargo is not installed: Rust is at https://rustup.rs)">
      <isset property="cargo.found"/>
    </condition>
    <fail message="fla2swf is not at ${fla2swf}: build it with cargo ${cargo.build.args}${cargo.hint}">
      <condition><not><available file="${fla2swf}"/></not></condition>
    </fail>
    <fail message="as2c is not at ${as2c}: build it with cargo ${cargo.build.args}${cargo.hint}">
      <condition><and><isset property="own.compiler"/><not><available file="${as2c}"/></not></and></condition>
    </fail>
    <fail message="The compiler given with -Dmtasc does not exist: ${mtasc}">
      <condition><not><available file="${mtasc}"/></not></condition>
    </fail>
  </target>

  <!-- The npm packages exactly as package-lock.json pins them, installed when missing or older than it. -->
  <target name="npm" description="Installs the npm packages package-lock.json pins, when missing or stale">
    <uptodate property="npm.current" srcfile="package-lock.json" targetfile="node_modules/.package-lock.json"/>
    <available property="npm.found" file="npm" filepath="${env.PATH}"/>
    <fail message="npm (Node.js 20 or newer) is needed: sudo apt-get install -y nodejs npm" unless:set="npm.current">
      <condition><not><isset property="npm.found"/></not></condition>
    </fail>
    <echo message="Installing npm packages from package-lock.json" unless:set="npm.current"/>
    <exec executable="npm" unless:set="npm.current" failonerror="false" resultproperty="npm.rc">
      <arg line="ci --no-audit --no-fund"/>
    </exec>
    <fail message="npm ci could not install the packages of package-lock.json (its messages are above)" unless:set="npm.current">
      <condition><not><equals arg1="${npm.rc}" arg2="0"/></not></condition>
    </fail>
  </target>

  <!-- The browser Ruffle plays in for the browser suite: Debian's Chromium, installed when run as root. -->
  <target name="chromium" description="Checks for Chromium (/usr/bin/chromium, or -Dchromium=...); installs Debian's with apt-get when run as root">
    <!-- Playwright's own browsers, when installed (npx playwright install chromium), serve as well. -->
    <condition property="chromium.found">
      <or>
        <available file="${chromium}"/>
        <available file="${env.PLAYWRIGHT_BROWSERS_PATH}" type="dir"/>
        <available file="${user.home}/.cache/ms-playwright" type="dir"/>
      </or>
    </condition>
    <condition property="may.apt">
      <and><not><isset property="chromium.found"/></not><equals arg1="${user.name}" arg2="root"/></and>
    </condition>
    <fail message="Chromium is needed for the browser suite: sudo apt-get install -y chromium">
      <condition><and><not><isset property="chromium.found"/></not><not><isset property="may.apt"/></not></and></condition>
    </fail>
    <echo message="Installing Debian's chromium with apt-get" if:set="may.apt"/>
    <exec executable="apt-get" if:set="may.apt" failonerror="false" resultproperty="apt.update.rc">
      <arg line="update -qq"/>
    </exec>
    <exec executable="apt-get" if:set="may.apt" failonerror="false" resultproperty="apt.rc">
      <env key="DEBIAN_FRONTEND" value="noninteractive"/>
      <arg line="install -y -qq chromium"/>
    </exec>
    <fail message="apt-get could not install chromium (its messages are above): apt-get install -y chromium" if:set="may.apt">
      <condition><not><equals arg1="${apt.rc}" arg2="0"/></not></condition>
    </fail>
  </target>

  <target name="announce" depends="tools">
    <condition property="compiler.kind" value="the project's own as2c" else="an external compiler">
      <isset property="own.compiler"/>
    </condition>
    <echo message="Compiling with ${mtasc} (${compiler.kind})"/>
  </target>

  <target name="build" depends="announce" description="Builds every movie into swf/ (default)">
    <all-examples/>
  </target>

  <target name="check-swf" depends="announce"
          description="Fails when swf/ is stale: a rebuild must be byte-identical">
    <delete dir="${check.dir}"/>
    <all-examples out="${check.dir}"/>
    <echo message="swf/ is current: every rebuilt movie is byte-identical."/>
  </target>

  <!-- One part of the suite: a command whose failure ends the build in one line naming the part. -->
  <macrodef name="suite-part">
    <attribute name="name"/>
    <attribute name="executable"/>
    <attribute name="args"/>
    <sequential>
      <local name="rc"/>
      <exec executable="@{executable}" failonerror="false" resultproperty="rc">
        <env key="AS2C" file="${as2c}"/>
        <arg line="@{args}"/>
      </exec>
      <fail message="@{name} failed (its messages are above): @{executable} @{args}">
        <condition><not><equals arg1="${rc}" arg2="0"/></not></condition>
      </fail>
    </sequential>
  </macrodef>

  <!-- A part that runs beside others (see test): its messages go to its own log, shown whole by
       suite-part-shown once all have ended; suite-part-verdict then ends the build if it failed. -->
  <property name="test.logs" location="build/test-logs"/>
  <macrodef name="suite-part-logged">
    <attribute name="id"/>
    <attribute name="name"/>
    <attribute name="executable"/>
    <attribute name="args"/>
    <sequential>
      <property name="part.@{id}" value="@{name}"/>
      <property name="command.@{id}" value="@{executable} @{args}"/>
      <exec executable="@{executable}" failonerror="false" resultproperty="rc.@{id}"
            output="${test.logs}/@{id}.log">
        <env key="AS2C" file="${as2c}"/>
        <arg line="@{args}"/>
      </exec>
    </sequential>
  </macrodef>
  <macrodef name="suite-part-shown">
    <attribute name="id"/>
    <sequential>
      <echo message="${line.separator}${part.@{id}}: ${command.@{id}}"/>
      <concat><fileset file="${test.logs}/@{id}.log"/></concat>
    </sequential>
  </macrodef>
  <macrodef name="suite-part-verdict">
    <attribute name="id"/>
    <sequential>
      <fail message="${part.@{id}} failed (its messages are above): ${command.@{id}}">
        <condition><not><equals arg1="${rc.@{id}}" arg2="0"/></not></condition>
      </fail>
    </sequential>
  </macrodef>

  <!-- The browser suite's settings (WORKERS, PW_PORT) are checked by its config: loaded here, first,
       a wrong one is told before the minutes the other parts take. -->
  <target name="browser-settings" depends="npm">
    <exec executable="node" failonerror="false" resultproperty="browser.settings.rc" errorproperty="browser.settings.problem">
      <arg value="--input-type=module"/><arg value="-e"/><arg value="await import('./playwright.config.js')"/>
    </exec>
    <fail message="${browser.settings.problem}">
      <condition><not><equals arg1="${browser.settings.rc}" arg2="0"/></not></condition>
    </fail>
  </target>

  <!-- The chapter's text and the model, the compiler's tests and the Ant targets' test each keep
       about a core busy or less, so they run at once; then the browser suite, which keeps both busy. -->
  <target name="test" depends="browser-settings,check-swf,chromium"
          description="Runs every test: chapter text and model, Ant targets, compiler and stage builder, swf/ current, browser suite, SWF regression runner (WORKERS=1: one browser)">
    <delete dir="${test.logs}"/>
    <mkdir dir="${test.logs}"/>
    <echo message="Running side by side: the chapter's text and the model, the compiler's and the stage builder's tests, the Ant targets' test"/>
    <parallel>
      <suite-part-logged id="unit" name="The chapter's text and the model" executable="node" args="--test tests/unit/ tests/model/"/>
      <suite-part-logged id="cargo" name="The compiler's and the stage builder's tests" executable="cargo" args="test --release --locked --workspace"/>
      <suite-part-logged id="ant" name="The Ant targets' test" executable="node" args="--test tests/ant/"/>
    </parallel>
    <suite-part-shown id="unit"/>
    <suite-part-shown id="cargo"/>
    <suite-part-shown id="ant"/>
    <suite-part-verdict id="unit"/>
    <suite-part-verdict id="cargo"/>
    <suite-part-verdict id="ant"/>
    <suite-part name="The browser suite" executable="npx" args="playwright test"/>
    <suite-part name="The SWF regression runner on the conformance programs and its own test folders" executable="node" args="--test tests/swf-test/"/>
  </target>

  <!-- Ruffle's regression-test folders under -Ddir (swftest/README.md); ./ch14 swf-test DIR... takes options too. -->
  <target name="swf-test" depends="npm,chromium" description="Runs the Ruffle-format test folders under -Ddir=DIR in Chromium (./ch14 swf-test --help)">
    <fail message="ant swf-test needs the folder to test: ant swf-test -Ddir=DIR" unless="dir"/>
    <exec executable="node" failonerror="false" resultproperty="swf.test.rc">
      <arg value="swftest/cli.js"/><arg file="${dir}"/>
    </exec>
    <fail message="swf-test: some tests failed or now pass (their lines are above)">
      <condition><not><equals arg1="${swf.test.rc}" arg2="0"/></not></condition>
    </fail>
  </target>

  <target name="play" depends="build,npm" description="Serves the teach-along page on 127.0.0.1 (port 8014; PORT=... to change)">
    <exec executable="node" failonerror="false">
      <arg value="server/server.js"/>
      <arg value="--port"/><arg value="${port}"/>
    </exec>
  </target>

  <target name="clean" description="Removes build/ (swf/ is kept: it is committed)">
    <delete dir="build"/>
  </target>
</project>
