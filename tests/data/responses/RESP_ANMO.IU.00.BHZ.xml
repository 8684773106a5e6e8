<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>ObsPy's obspy.io.xseed version 1.5.2</Source>
  <Module>ObsPy 1.5.2</Module>
  <ModuleURI>https://www.obspy.org</ModuleURI>
  <Created>2026-12-17T14:37:14.770223Z</Created>
  <Network code="IU">
    <Station code="ANMO">
      <Latitude unit="DEGREES">0.0</Latitude>
      <Longitude unit="DEGREES">0.0</Longitude>
      <Elevation unit="METERS">123456.0</Elevation>
      <Site>
        <Name/>
      </Site>
      <CreationDate>2026-12-17T14:37:14.768458Z</CreationDate>
      <Channel code="BHZ" startDate="2002-11-19T21:07:00.000000Z" endDate="2008-06-30T00:00:00.000000Z" locationCode="00">
        <Latitude unit="DEGREES">0.0</Latitude>
        <Longitude unit="DEGREES">0.0</Longitude>
        <Elevation unit="METERS">123456.0</Elevation>
        <Depth unit="METERS">123456.0</Depth>
        <SampleRate>20.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>924400000.0</Value>
            <Frequency>0.02</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>Digital Counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>86083.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-59.4313</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-22.7121</Real>
                <Imaginary minusError="0.0" plusError="0.0">27.1065</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-22.7121</Real>
                <Imaginary minusError="0.0" plusError="0.0">-27.1065</Imaginary>
              </Pole>
              <Pole number="3">
                <Real minusError="0.0" plusError="0.0">-0.0048004</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="4">
                <Real minusError="0.0" plusError="0.0">-0.073199</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>2204.0</Value>
              <Frequency>0.02</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">5120.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>419430.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>-0.00109707</Numerator>
              <Numerator>-0.000993327</Numerator>
              <Numerator>-0.00133316</Numerator>
              <Numerator>-0.00170526</Numerator>
              <Numerator>-0.00205384</Numerator>
              <Numerator>-0.00235065</Numerator>
              <Numerator>-0.00257156</Numerator>
              <Numerator>-0.00269373</Numerator>
              <Numerator>-0.00269337</Numerator>
              <Numerator>-0.00254709</Numerator>
              <Numerator>-0.00223115</Numerator>
              <Numerator>-0.00172301</Numerator>
              <Numerator>-0.00099927</Numerator>
              <Numerator>-3.46562e-05</Numerator>
              <Numerator>0.0012198</Numerator>
              <Numerator>0.00311383</Numerator>
              <Numerator>0.00689755</Numerator>
              <Numerator>0.00896712</Numerator>
              <Numerator>0.0123598</Numerator>
              <Numerator>0.0160748</Numerator>
              <Numerator>0.0199682</Numerator>
              <Numerator>0.0239632</Numerator>
              <Numerator>0.0279916</Numerator>
              <Numerator>0.0319878</Numerator>
              <Numerator>0.0358841</Numerator>
              <Numerator>0.0396135</Numerator>
              <Numerator>0.0431082</Numerator>
              <Numerator>0.0463032</Numerator>
              <Numerator>0.0491314</Numerator>
              <Numerator>0.0515184</Numerator>
              <Numerator>0.0533261</Numerator>
              <Numerator>0.0535984</Numerator>
              <Numerator>0.0535984</Numerator>
              <Numerator>0.0533261</Numerator>
              <Numerator>0.0515184</Numerator>
              <Numerator>0.0491314</Numerator>
              <Numerator>0.0463032</Numerator>
              <Numerator>0.0431082</Numerator>
              <Numerator>0.0396135</Numerator>
              <Numerator>0.0358841</Numerator>
              <Numerator>0.0319878</Numerator>
              <Numerator>0.0279916</Numerator>
              <Numerator>0.0239632</Numerator>
              <Numerator>0.0199682</Numerator>
              <Numerator>0.0160748</Numerator>
              <Numerator>0.0123598</Numerator>
              <Numerator>0.00896712</Numerator>
              <Numerator>0.00689755</Numerator>
              <Numerator>0.00311383</Numerator>
              <Numerator>0.0012198</Numerator>
              <Numerator>-3.46562e-05</Numerator>
              <Numerator>-0.00099927</Numerator>
              <Numerator>-0.00172301</Numerator>
              <Numerator>-0.00223115</Numerator>
              <Numerator>-0.00254709</Numerator>
              <Numerator>-0.00269337</Numerator>
              <Numerator>-0.00269373</Numerator>
              <Numerator>-0.00257156</Numerator>
              <Numerator>-0.00235065</Numerator>
              <Numerator>-0.00205384</Numerator>
              <Numerator>-0.00170526</Numerator>
              <Numerator>-0.00133316</Numerator>
              <Numerator>-0.000993327</Numerator>
              <Numerator>-0.00109707</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">5120.0</InputSampleRate>
              <Factor>16</Factor>
              <Offset>0</Offset>
              <Delay>0.006</Delay>
              <Correction>0.003027</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>0.000153855</Numerator>
              <Numerator>0.00031277</Numerator>
              <Numerator>0.000452861</Numerator>
              <Numerator>0.00039578</Numerator>
              <Numerator>-4.84389e-05</Numerator>
              <Numerator>-0.000992496</Numerator>
              <Numerator>-0.00235471</Numerator>
              <Numerator>-0.00378932</Numerator>
              <Numerator>-0.00472855</Numerator>
              <Numerator>-0.00456471</Numerator>
              <Numerator>-0.00293407</Numerator>
              <Numerator>7.16545e-06</Numerator>
              <Numerator>0.00346095</Numerator>
              <Numerator>0.00613788</Numerator>
              <Numerator>0.00669753</Numerator>
              <Numerator>0.00435528</Numerator>
              <Numerator>-0.000588914</Numerator>
              <Numerator>-0.00657815</Numerator>
              <Numerator>-0.0111658</Numerator>
              <Numerator>-0.0118968</Numerator>
              <Numerator>-0.00742773</Numerator>
              <Numerator>0.00157168</Numerator>
              <Numerator>0.0122001</Numerator>
              <Numerator>0.0200547</Numerator>
              <Numerator>0.0208071</Numerator>
              <Numerator>0.0121336</Numerator>
              <Numerator>-0.00474761</Numerator>
              <Numerator>-0.0246521</Numerator>
              <Numerator>-0.0395029</Numerator>
              <Numerator>-0.0407417</Numerator>
              <Numerator>-0.0223578</Numerator>
              <Numerator>0.0165229</Numerator>
              <Numerator>0.0705056</Numerator>
              <Numerator>0.128823</Numerator>
              <Numerator>0.178128</Numerator>
              <Numerator>0.206351</Numerator>
              <Numerator>0.206351</Numerator>
              <Numerator>0.178128</Numerator>
              <Numerator>0.128823</Numerator>
              <Numerator>0.0705056</Numerator>
              <Numerator>0.0165229</Numerator>
              <Numerator>-0.0223578</Numerator>
              <Numerator>-0.0407417</Numerator>
              <Numerator>-0.0395029</Numerator>
              <Numerator>-0.0246521</Numerator>
              <Numerator>-0.00474761</Numerator>
              <Numerator>0.0121336</Numerator>
              <Numerator>0.0208071</Numerator>
              <Numerator>0.0200547</Numerator>
              <Numerator>0.0122001</Numerator>
              <Numerator>0.00157168</Numerator>
              <Numerator>-0.00742773</Numerator>
              <Numerator>-0.0118968</Numerator>
              <Numerator>-0.0111658</Numerator>
              <Numerator>-0.00657815</Numerator>
              <Numerator>-0.000588914</Numerator>
              <Numerator>0.00435528</Numerator>
              <Numerator>0.00669753</Numerator>
              <Numerator>0.00613788</Numerator>
              <Numerator>0.00346095</Numerator>
              <Numerator>7.16545e-06</Numerator>
              <Numerator>-0.00293407</Numerator>
              <Numerator>-0.00456471</Numerator>
              <Numerator>-0.00472855</Numerator>
              <Numerator>-0.00378932</Numerator>
              <Numerator>-0.00235471</Numerator>
              <Numerator>-0.000992496</Numerator>
              <Numerator>-4.84389e-05</Numerator>
              <Numerator>0.00039578</Numerator>
              <Numerator>0.000452861</Numerator>
              <Numerator>0.00031277</Numerator>
              <Numerator>0.000153855</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">320.0</InputSampleRate>
              <Factor>4</Factor>
              <Offset>0</Offset>
              <Delay>0.111</Delay>
              <Correction>0.064648</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="5">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>0.00028488</Numerator>
              <Numerator>0.00153605</Numerator>
              <Numerator>0.00294949</Numerator>
              <Numerator>0.00248944</Numerator>
              <Numerator>-0.000497392</Numerator>
              <Numerator>-0.00278111</Numerator>
              <Numerator>-0.000799809</Numerator>
              <Numerator>0.00318005</Numerator>
              <Numerator>0.00268281</Numerator>
              <Numerator>-0.00288342</Numerator>
              <Numerator>-0.00503823</Numerator>
              <Numerator>0.00132459</Numerator>
              <Numerator>0.00731891</Numerator>
              <Numerator>0.00180785</Numerator>
              <Numerator>-0.00872253</Numerator>
              <Numerator>-0.00649492</Numerator>
              <Numerator>0.0082938</Numerator>
              <Numerator>0.0122901</Numerator>
              <Numerator>-0.00507334</Numerator>
              <Numerator>-0.0182834</Numerator>
              <Numerator>-0.00177264</Numerator>
              <Numerator>0.0231033</Numerator>
              <Numerator>0.0129041</Numerator>
              <Numerator>-0.024894</Numerator>
              <Numerator>-0.0289909</Numerator>
              <Numerator>0.0210329</Numerator>
              <Numerator>0.0516156</Numerator>
              <Numerator>-0.00654238</Numerator>
              <Numerator>-0.0873812</Numerator>
              <Numerator>-0.0362034</Numerator>
              <Numerator>0.184223</Numerator>
              <Numerator>0.399321</Numerator>
              <Numerator>0.399321</Numerator>
              <Numerator>0.184223</Numerator>
              <Numerator>-0.0362034</Numerator>
              <Numerator>-0.0873812</Numerator>
              <Numerator>-0.00654238</Numerator>
              <Numerator>0.0516156</Numerator>
              <Numerator>0.0210329</Numerator>
              <Numerator>-0.0289909</Numerator>
              <Numerator>-0.024894</Numerator>
              <Numerator>0.0129041</Numerator>
              <Numerator>0.0231033</Numerator>
              <Numerator>-0.00177264</Numerator>
              <Numerator>-0.0182834</Numerator>
              <Numerator>-0.00507334</Numerator>
              <Numerator>0.0122901</Numerator>
              <Numerator>0.0082938</Numerator>
              <Numerator>-0.00649492</Numerator>
              <Numerator>-0.00872253</Numerator>
              <Numerator>0.00180785</Numerator>
              <Numerator>0.00731891</Numerator>
              <Numerator>0.00132459</Numerator>
              <Numerator>-0.00503823</Numerator>
              <Numerator>-0.00288342</Numerator>
              <Numerator>0.00268281</Numerator>
              <Numerator>0.00318005</Numerator>
              <Numerator>-0.000799809</Numerator>
              <Numerator>-0.00278111</Numerator>
              <Numerator>-0.000497392</Numerator>
              <Numerator>0.00248944</Numerator>
              <Numerator>0.00294949</Numerator>
              <Numerator>0.00153605</Numerator>
              <Numerator>0.00028488</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">80.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.394</Delay>
              <Correction>0.38125</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="6">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>0.00028488</Numerator>
              <Numerator>0.00153605</Numerator>
              <Numerator>0.00294949</Numerator>
              <Numerator>0.00248944</Numerator>
              <Numerator>-0.000497392</Numerator>
              <Numerator>-0.00278111</Numerator>
              <Numerator>-0.000799809</Numerator>
              <Numerator>0.00318005</Numerator>
              <Numerator>0.00268281</Numerator>
              <Numerator>-0.00288342</Numerator>
              <Numerator>-0.00503823</Numerator>
              <Numerator>0.00132459</Numerator>
              <Numerator>0.00731891</Numerator>
              <Numerator>0.00180785</Numerator>
              <Numerator>-0.00872253</Numerator>
              <Numerator>-0.00649492</Numerator>
              <Numerator>0.0082938</Numerator>
              <Numerator>0.0122901</Numerator>
              <Numerator>-0.00507334</Numerator>
              <Numerator>-0.0182834</Numerator>
              <Numerator>-0.00177264</Numerator>
              <Numerator>0.0231033</Numerator>
              <Numerator>0.0129041</Numerator>
              <Numerator>-0.024894</Numerator>
              <Numerator>-0.0289909</Numerator>
              <Numerator>0.0210329</Numerator>
              <Numerator>0.0516156</Numerator>
              <Numerator>-0.00654238</Numerator>
              <Numerator>-0.0873812</Numerator>
              <Numerator>-0.0362034</Numerator>
              <Numerator>0.184223</Numerator>
              <Numerator>0.399321</Numerator>
              <Numerator>0.399321</Numerator>
              <Numerator>0.184223</Numerator>
              <Numerator>-0.0362034</Numerator>
              <Numerator>-0.0873812</Numerator>
              <Numerator>-0.00654238</Numerator>
              <Numerator>0.0516156</Numerator>
              <Numerator>0.0210329</Numerator>
              <Numerator>-0.0289909</Numerator>
              <Numerator>-0.024894</Numerator>
              <Numerator>0.0129041</Numerator>
              <Numerator>0.0231033</Numerator>
              <Numerator>-0.00177264</Numerator>
              <Numerator>-0.0182834</Numerator>
              <Numerator>-0.00507334</Numerator>
              <Numerator>0.0122901</Numerator>
              <Numerator>0.0082938</Numerator>
              <Numerator>-0.00649492</Numerator>
              <Numerator>-0.00872253</Numerator>
              <Numerator>0.00180785</Numerator>
              <Numerator>0.00731891</Numerator>
              <Numerator>0.00132459</Numerator>
              <Numerator>-0.00503823</Numerator>
              <Numerator>-0.00288342</Numerator>
              <Numerator>0.00268281</Numerator>
              <Numerator>0.00318005</Numerator>
              <Numerator>-0.000799809</Numerator>
              <Numerator>-0.00278111</Numerator>
              <Numerator>-0.000497392</Numerator>
              <Numerator>0.00248944</Numerator>
              <Numerator>0.00294949</Numerator>
              <Numerator>0.00153605</Numerator>
              <Numerator>0.00028488</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.788</Delay>
              <Correction>0.7625</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
