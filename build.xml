<?xml version="1.0" encoding="UTF-8"?>
<!--
  Builds Chapter 14's movies the way a Flash developer built them with MTASC:
  each FLA equivalent becomes a stage SWF (fla2swf, the job swfmill did), then
  the compiler adds the AS2 classes to it:

    mtasc -swf build/stage/ch14_01.swf -out swf/ch14_01.swf -main -version 8
          -cp as2 Ch14_01.as

  The stage SWF carries the size and frame rate (MTASC's -header would make a
  new SWF and drop the stage, so it is not given).

  Targets: build (default), test, play, clean.
  Use the real MTASC instead of the project's own compiler:
    ant -Dmtasc=/path/to/mtasc
-->
<project name="ch14-inverse-kinematics" default="build" basedir=".">

  <property name="mtasc" location="target/release/as2c"/>
  <property name="fla2swf" location="target/release/fla2swf"/>
  <property name="swf.dir" location="swf"/>
  <property name="stage.dir" location="build/stage"/>
  <property name="check.dir" location="build/check"/>
  <property name="port" value="8014"/>

  <condition property="own.compiler">
    <equals arg1="${mtasc}" arg2="${basedir}/target/release/as2c"/>
  </condition>

  <!-- Builds one example: its FLA equivalent into a stage SWF, then its class (and the probe) into that. -->
  <macrodef name="example">
    <attribute name="name"/>
    <attribute name="class"/>
    <attribute name="out" default="${swf.dir}"/>
    <sequential>
      <local name="rc"/>
      <local name="rejected.msg"/>
      <mkdir dir="${stage.dir}"/>
      <exec executable="${fla2swf}" failonerror="true">
        <arg file="fla_equivalents/@{name}.toml"/>
        <arg value="-o"/><arg file="${stage.dir}/@{name}.swf"/>
        <arg value="--manifest"/><arg file="${stage.dir}/@{name}.json"/>
      </exec>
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
      <echo message="${rejected.msg}" level="warning" if:set="rejected.msg" xmlns:if="ant:if"/>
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

  <!-- The chapter's movies in the book's order, then the exercises. -->
  <macrodef name="all-examples">
    <attribute name="out" default="${swf.dir}"/>
    <sequential>
      <example out="@{out}" name="ch14_01" class="Ch14_01"/>
      <example out="@{out}" name="ch14_02" class="Ch14_02"/>
      <example out="@{out}" name="drag_two_segments_inline" class="DragTwoSegmentsInline"/>
      <example out="@{out}" name="ch14_03" class="Ch14_03"/>
      <example out="@{out}" name="ch14_04" class="Ch14_04"/>
      <example out="@{out}" name="ch14_05" class="Ch14_05"/>
      <example out="@{out}" name="ch14_06" class="Ch14_06"/>
      <example out="@{out}" name="reach_with_reach_function" class="ReachWithReachFunction"/>
      <example out="@{out}" name="ch14_07" class="Ch14_07"/>
      <example out="@{out}" name="ch14_08" class="Ch14_08"/>
      <example out="@{out}" name="ch14_09" class="Ch14_09"/>
      <example out="@{out}" name="law_of_cosines_bend_other" class="LawOfCosinesBendOther"/>
      <!-- Beyond the chapter: this project's answers to the exercises the chapter leaves open. -->
      <example out="@{out}" name="bend_either_way" class="BendEitherWay"/>
      <example out="@{out}" name="basketball" class="Basketball"/>
      <example out="@{out}" name="two_arms_play_catch" class="TwoArmsPlayCatch"/>
    </sequential>
  </macrodef>

  <target name="tools" description="Builds the compiler (as2c) and the stage builder (fla2swf)">
    <exec executable="cargo" failonerror="true">
      <arg line="build --release --locked -p as2c -p fla2swf"/>
    </exec>
  </target>

  <target name="announce">
    <condition property="compiler.kind" value="the project's own as2c" else="an external compiler">
      <isset property="own.compiler"/>
    </condition>
    <echo message="Compiling with ${mtasc} (${compiler.kind})"/>
  </target>

  <target name="build" depends="tools,announce" description="Builds every movie into swf/ (default)">
    <all-examples/>
  </target>

  <target name="check-swf" depends="tools,announce"
          description="Fails when swf/ is stale: a rebuild must be byte-identical">
    <delete dir="${check.dir}"/>
    <all-examples out="${check.dir}"/>
    <echo message="swf/ is current: every rebuilt movie is byte-identical."/>
  </target>

  <target name="test" depends="check-swf"
          description="Runs every test: compiler and stage builder, chapter text, swf/ current, browser suite">
    <exec executable="cargo" failonerror="true">
      <arg line="test --release --locked --workspace"/>
    </exec>
    <exec executable="node" failonerror="true">
      <arg line="--test tests/unit/ tests/model/"/>
    </exec>
    <exec executable="npx" failonerror="true">
      <arg line="playwright test"/>
    </exec>
  </target>

  <target name="play" depends="build" description="Serves the teach-along page on 127.0.0.1">
    <exec executable="node" failonerror="true">
      <arg value="web/server.js"/>
      <arg value="--port"/><arg value="${port}"/>
    </exec>
  </target>

  <target name="clean" description="Removes build/ (swf/ is kept: it is committed)">
    <delete dir="build"/>
  </target>
</project>
